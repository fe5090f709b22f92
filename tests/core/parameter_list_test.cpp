// ParameterList's typed access: a number set directly is checked as its text would be, so a
// study's axes and draws need no text round trip.
#include "vbi/core/parameter_list.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../support/input_error.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

using vbi::test::input_error_message;

TEST_CASE("parameter list: set_number checks what the text would be checked for",
          "[io][parameters]") {
  double speed = 15.0;
  int order = 3;
  std::size_t replicates = 20;
  std::optional<double> level;
  std::vector<double> masses{1.0, 2.0};
  std::vector<double> levels{0.0, 0.01};
  std::string model = "half_car";
  ParameterList list;
  list.add("vehicle.speed", speed, "m/s", "speed", Range::positive());
  list.add("solver.max_order", order, "", "order", {1.0, 5.0});
  list.add("study.replicates", replicates, "", "replicates", Range::at_least(1));
  list.add("road.psd_level", level, "m^3", "level", Range::positive(), "");
  list.add("vehicle.axle_mass", masses, "kg", "masses", Range::positive());
  list.add("ensemble.damping_ratios", levels, "", "levels", {0.0, 1.0, false, true}, 2);
  list.add_choice("vehicle.model", model, "model", {"quarter_car", "half_car"});

  SECTION("a number is stored bit for bit, an integer as one, a list as a list of one") {
    const double x = 0.1 + 0.2;  // 0.30000000000000004: exact, not a rounded text
    list.set_number("vehicle.speed", x);
    CHECK(speed == x);
    CHECK(list.number("vehicle.speed") == x);
    list.set_number("solver.max_order", 4.0);
    CHECK(order == 4);
    list.set_number("study.replicates", 7.0);
    CHECK(replicates == 7u);
    list.set_number("road.psd_level", 16e-6);
    CHECK(level == 16e-6);
    list.set_number("vehicle.axle_mass", 700.0);
    CHECK(masses == std::vector<double>{700.0});
    CHECK(list.number("vehicle.axle_mass") == 700.0);
  }
  SECTION("the text's checks refuse the same values, naming the key") {
    CHECK_THAT(input_error_message([&] { list.set_number("vehicle.speed", -1.0); }),
               Catch::StartsWith("vehicle.speed = '-1'") && Catch::Contains("> 0"));
    CHECK_THAT(input_error_message([&] { list.set_number("vehicle.speed", std::nan("")); }),
               Catch::StartsWith("vehicle.speed") && Catch::Contains("finite"));
    CHECK_THAT(input_error_message([&] { list.set_number("solver.max_order", 2.5); }),
               Catch::StartsWith("solver.max_order = '2.5'") && Catch::Contains("integer"));
    CHECK_THAT(input_error_message([&] { list.set_number("solver.max_order", 6.0); }),
               Catch::Contains("integer 1 .. 5"));
    CHECK_THAT(input_error_message([&] { list.set_number("study.replicates", 1e30); }),
               Catch::Contains("at most"));
    CHECK_THAT(input_error_message([&] { list.set_number("vehicle.axle_mass", 0.0); }),
               Catch::Contains("every value must be > 0"));
    CHECK_THAT(input_error_message([&] { list.set_number("ensemble.damping_ratios", 0.02); }),
               Catch::Contains("at least 2 values"));
    CHECK(speed == 15.0);  // a refused value changes nothing
    CHECK(order == 3);
  }
  SECTION("a key that takes no number says what it takes") {
    CHECK_FALSE(list.takes_number("vehicle.model"));
    CHECK(list.takes_number("vehicle.speed"));
    CHECK_THAT(input_error_message([&] { list.set_number("vehicle.model", 2.0); }),
               Catch::StartsWith("vehicle.model") &&
                   Catch::Contains("takes no number (it is quarter_car | half_car)"));
    CHECK_THAT(input_error_message([&] { list.set_number("vehicle.mass", 2.0); }),
               Catch::Contains("unknown key"));
    CHECK_FALSE(list.number("vehicle.model").has_value());
  }
  SECTION("unset values have no number") {
    CHECK_FALSE(list.number("road.psd_level").has_value());
    CHECK_FALSE(list.number("vehicle.axle_mass").has_value());  // two values, not one
  }
}
