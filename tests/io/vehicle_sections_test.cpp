// Further vehicles as sections ([vehicle.N], keys vehicle.N.*), each any preset or vehicle file
// with its own keys and gravity; the traffic.* lists are their shorthand (io/parameters.hpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "../support/input_error.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/vehicle/multibody_spec.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

using Keys = std::vector<std::pair<std::string, std::string>>;

Scenario scenario_of(const Keys& keys) {
  Config c;
  for (const auto& [k, v] : keys) c.set(k, v);
  return with_key_locations(c, [&] { return read_scenario(c); });
}

/// The message of the InputError reading `keys` throws, or "" if it throws none.
std::string refusal(const Keys& keys) {
  return vbi::test::input_error_message([&] { (void)scenario_of(keys); });
}

/// The message of the error a crossing of `keys` ends in (the library's checks, named as the
/// configuration gave the key), or "" if it runs.
std::string crossing_refusal(const Keys& keys) {
  Config c;
  for (const auto& [k, v] : keys) c.set(k, v);
  return vbi::test::input_error_message(
      [&] { (void)with_key_locations(c, [&] { return simulate_crossing(read_scenario(c)); }); });
}

const VehicleSpec& vehicle_spec(const Load& load) { return std::get<VehicleSpec>(load); }

const std::string data = std::string(VBI_SOURCE_DIR) + "/data/vehicles/";

}  // namespace

TEST_CASE("vehicle sections: two different vehicle files meet on the bridge, each with its own "
          "gravity",
          "[io][traffic]") {
  const Scenario s = scenario_of({{"vehicle.model", "file"},
                                  {"vehicle.file", data + "tractor_semitrailer.ini"},
                                  {"vehicle.gravity", "9.81"},
                                  {"vehicle.speed", "20"},
                                  {"vehicle.start", "-5"},
                                  {"vehicle.2.model", "file"},
                                  {"vehicle.2.file", data + "tandem_truck.ini"},
                                  {"vehicle.2.gravity", "9.5"},
                                  {"vehicle.2.direction", "backward"},
                                  {"vehicle.2.start", "25"},
                                  {"vehicle.2.speed", "15"}});
  REQUIRE(vehicle_of(s) != nullptr);
  CHECK_THAT(vehicle_of(s)->multibody->source, Catch::Contains("tractor_semitrailer.ini"));
  CHECK(vehicle_of(s)->gravity == 9.81);
  REQUIRE(s.traffic.size() == 1);
  const VehicleSpec& other = vehicle_spec(s.traffic[0].load);
  REQUIRE(other.multibody != nullptr);
  CHECK_THAT(other.multibody->source, Catch::Contains("tandem_truck.ini"));
  CHECK(other.gravity == 9.5);
  CHECK(other.multibody->gravity == 9.5);
  CHECK(s.traffic[0].motion.direction == Direction::backward);
  CHECK(s.traffic[0].motion.start == 25.0);
  CHECK(s.traffic[0].motion.speed == 15.0);
  // They cross each other on the deck, to the end.
  const CrossingResult r = simulate_crossing(s);
  CHECK(r.history.n_rows() > 100);
  const auto w = r.history.column("bridge_mid_disp");
  for (double v : w) REQUIRE(std::isfinite(v));
}

TEST_CASE("vehicle sections: a vehicle standing at midspan weighs its own gravity (static "
          "deflection W L^3 / 48 EJ)",
          "[io][traffic]") {
  // Vehicle 2, a quarter car, stands at midspan until t = 100 s while vehicle 1 is far on the
  // approach: at t = 0 the deck is in the static equilibrium under vehicle 2's weight alone, a
  // point load at a node, exact for the Hermite mesh: w = -W L^3 / (48 EJ), W = m g2.
  const double g2 = 5.0;
  const Scenario s = scenario_of({{"vehicle.model", "half_car"},
                                  {"vehicle.start", "-60"},
                                  {"vehicle.2.model", "quarter_car"},
                                  {"vehicle.2.gravity", "5"},
                                  {"vehicle.2.start", "7.5"},
                                  {"vehicle.2.start_time", "100"},
                                  {"solver.end", "0.01"}});
  const VehicleSpec& q = vehicle_spec(s.traffic.at(0).load);
  CHECK(q.gravity == g2);
  double mass = q.body_mass;
  for (const Axle& a : q.axles) mass += a.unsprung_mass;
  const CrossingResult r = simulate_crossing(s);
  const double l = 15, ej = 3.5e10 * 0.5273;
  const double exact = -mass * g2 * l * l * l / (48 * ej);
  CHECK(r.history.column("bridge_mid_disp").front() == Approx(exact).epsilon(1e-9));
}

TEST_CASE("vehicle sections: the traffic.* lists are their shorthand", "[io][traffic]") {
  const Scenario lists = scenario_of({{"traffic.models", "quarter_car,half_car"},
                                      {"traffic.speeds", "10,12"},
                                      {"traffic.directions", "forward,backward"},
                                      {"traffic.headway", "20"}});
  const Scenario sections = scenario_of({{"vehicle.2.model", "quarter_car"},
                                         {"vehicle.2.speed", "10"},
                                         {"vehicle.3.model", "half_car"},
                                         {"vehicle.3.speed", "12"},
                                         {"vehicle.3.direction", "backward"},
                                         {"traffic.headway", "20"}});
  REQUIRE(lists.traffic.size() == 2);
  REQUIRE(sections.traffic.size() == 2);
  for (std::size_t j = 0; j < 2; ++j) {
    CHECK(lists.traffic[j].motion.start == sections.traffic[j].motion.start);
    CHECK(lists.traffic[j].motion.speed == sections.traffic[j].motion.speed);
    CHECK(lists.traffic[j].motion.direction == sections.traffic[j].motion.direction);
    CHECK(vehicle_spec(lists.traffic[j].load).axles.size() ==
          vehicle_spec(sections.traffic[j].load).axles.size());
  }
  CHECK(sections.traffic[0].motion.start == 0.0 - 20.0);  // a convoy behind vehicle 1
  CHECK(sections.traffic[1].motion.start == 15.0);        // the mirror of vehicle 1's start
  // traffic.count takes the first of the sections.
  const Scenario first = scenario_of({{"vehicle.2.model", "quarter_car"},
                                      {"vehicle.3.model", "half_car"},
                                      {"traffic.count", "1"},
                                      {"traffic.headway", "20"}});
  CHECK(first.traffic.size() == 1);
}

TEST_CASE("vehicle sections: vehicle.gravity reaches a further vehicle of another model, and the "
          "same model keeps vehicle 1's changes",
          "[io][traffic]") {
  const Scenario s = scenario_of({{"vehicle.model", "half_car"},
                                  {"vehicle.gravity", "9.0"},
                                  {"vehicle.body_mass", "20000"},
                                  {"vehicle.2.model", "quarter_car"},
                                  {"vehicle.3.model", "half_car"},
                                  {"vehicle.4.model", "half_car"},
                                  {"vehicle.4.body_mass", "15000"},
                                  {"traffic.headway", "20"}});
  REQUIRE(s.traffic.size() == 3);
  CHECK(vehicle_spec(s.traffic[0].load).gravity == 9.0);
  CHECK(vehicle_spec(s.traffic[0].load).body_mass ==
        find_vehicle_preset("quarter_car")->spec.body_mass);
  CHECK(vehicle_spec(s.traffic[1].load).body_mass == 20000.0);  // vehicle 1's vehicle
  CHECK(vehicle_spec(s.traffic[2].load).body_mass == 15000.0);  // its own change
  CHECK(vehicle_spec(s.traffic[2].load).gravity == 9.0);
}

TEST_CASE("vehicle sections: bad sections are one line naming the key", "[io][traffic]") {
  CHECK_THAT(refusal({{"vehicle.3.model", "quarter_car"}, {"traffic.headway", "20"}}),
             Catch::StartsWith("vehicle.3") && Catch::Contains("no [vehicle.2]"));
  CHECK_THAT(refusal({{"vehicle.02.speed", "10"}}),
             Catch::StartsWith("vehicle.02.speed") && Catch::Contains("leading zero"));
  CHECK_THAT(refusal({{"vehicle.123456789012345678901.speed", "10"}}),
             Catch::Contains("at most 1000 further vehicles"));
  CHECK_THAT(refusal({{"vehicle.1.speed", "10"}}),
             Catch::StartsWith("vehicle.1.speed") && Catch::Contains("[vehicle]"));
  CHECK_THAT(refusal({{"vehicle.2.model", "quarter_car"}, {"traffic.speeds", "10"}}),
             Catch::StartsWith("traffic.models") && Catch::Contains("[vehicle.N] sections"));
  CHECK_THAT(refusal({{"vehicle.2.model", "tractor_semitrailer"}, {"vehicle.2.body_mass", "1"}}),
             Catch::StartsWith("vehicle.2.body_mass") && Catch::Contains("multibody"));
  CHECK_THAT(refusal({{"vehicle.2.model", "quarter_car"}, {"vehicle.2.speed", "-1"}}),
             Catch::StartsWith("vehicle.2.speed = '-1'"));
  CHECK_THAT(refusal({{"vehicle.2.model", "quarter_car"}}),
             Catch::StartsWith("traffic.headway") && Catch::Contains("vehicle.N.start"));
  CHECK_THAT(refusal({{"vehicle.2.model", "moving_force"}, {"vehicle.2.start", "-20"}}),
             Catch::StartsWith("vehicle.2.model") && Catch::Contains("not a mix"));
  // The library's checks of a further vehicle name its list entry; a section's own key is named.
  {
    CHECK_THAT(crossing_refusal({{"vehicle.model", "moving_force"},
                                 {"vehicle.2.model", "moving_force"},
                                 {"vehicle.2.start", "5"}}),
               Catch::StartsWith("vehicle.2.start = '5'") &&
                   Catch::Contains("starts off the bridge"));
    CHECK_THAT(crossing_refusal({{"vehicle.model", "moving_force"},
                                 {"traffic.models", "moving_force"},
                                 {"traffic.starts", "5"}}),
               Catch::StartsWith("traffic.starts = 'vehicle 2: 5'"));
  }
  try {
    Config c;
    c.set("vehicle.2.sped", "10");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("vehicle.2.sped") && Catch::Contains("unknown key"));
  }
}
