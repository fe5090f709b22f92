// The configuration and the parameter declarations: sources, precedence, typed parsing with the
// range checked at the declaration, and errors that name a real key.
#include "vbi/io/config.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "vbi/core/error.hpp"
#include "vbi/core/text.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;

namespace {

/// The error a run's keys with `key` = `value` give (empty: none).
std::string error_of(const std::string& key, const std::string& value) {
  Config c;
  c.set(key, value);
  try {
    read_scenario(c);
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string();
}

}  // namespace

TEST_CASE("config: defaults, file, command line wins", "[io]") {
  const std::string path = "config_test_tmp.ini";
  {
    std::ofstream out(path);
    out << "[bridge]\nspans = 10, 12\nelements_per_span = 8\n";
  }
  const Config config = Config::from_sources(path, {{"bridge.elements_per_span", "4"}});
  const RunParameters p = read_parameters(config);
  CHECK(p.beam.span_lengths == std::vector<double>{10, 12});
  CHECK(p.beam.elements_per_span == 4);
  CHECK(p.beam.youngs_modulus == BeamSpec{}.youngs_modulus);  // the default is the spec's
  CHECK_FALSE(config.has("bridge.youngs_modulus"));
  CHECK(config.has("bridge.spans"));
  std::remove(path.c_str());
}

TEST_CASE("config: bad input names the key", "[io]") {
  CHECK_THROWS_WITH(Config::from_sources(std::string("no_such_file.ini"), {}),
                    Catch::StartsWith("--config"));
  CHECK_THROWS_WITH(Config::from_sources(std::nullopt, {{"bridge.colour", "red"}}),
                    Catch::StartsWith("bridge.colour"));
  CHECK_THAT(error_of("bridge.youngs_modulus", "3.5e10x"),
             Catch::StartsWith("bridge.youngs_modulus") && Catch::Contains("finite number"));
  CHECK_THAT(error_of("bridge.youngs_modulus", "-1"), Catch::Contains("must be > 0 [Pa]"));
  CHECK_THAT(error_of("bridge.spans", "15,,3"), Catch::StartsWith("bridge.spans"));
  CHECK_THAT(error_of("bridge.damage", "6:9"), Catch::StartsWith("bridge.damage"));
  // A cross-field invariant found by the library (damage beyond the 15 m bridge) names its key.
  CHECK_THAT(error_of("bridge.damage", "10:20:0.5"),
             Catch::StartsWith("bridge.damage") && Catch::Contains("within [0, 15] m"));
  CHECK_THAT(error_of("bridge.damping_modes", "1"), Catch::StartsWith("bridge.damping_modes"));
  CHECK_THAT(error_of("solver.theta", "1.3"), Catch::StartsWith("solver.theta"));
  CHECK_THAT(error_of("solver.newmark_gamma", "0.4"), Catch::StartsWith("solver.newmark_gamma"));
  CHECK_THAT(error_of("solver.rtol", "0"), Catch::StartsWith("solver.rtol"));
  CHECK_THAT(error_of("road.n_min", "5"), Catch::StartsWith("road.n_min"));
  CHECK_THAT(error_of("vehicle.axle_mass", "700,700,700"),
             Catch::StartsWith("vehicle.axle_mass") && Catch::Contains("2 axles"));
  CHECK_THAT(error_of("vehicle.axle_offsets", "-1,1"), Catch::StartsWith("vehicle.axle_offsets"));
  const std::string path = "config_test_unknown.ini";
  {
    std::ofstream out(path);
    out << "[bridge]\nspanz = 10\n";
  }
  CHECK_THROWS_WITH(Config::from_sources(path, {}), Catch::StartsWith("bridge.spanz"));
  std::remove(path.c_str());
}

TEST_CASE("parameters: every key declared once, with its default taken from the specs", "[io]") {
  const auto& infos = parameter_infos();
  for (std::size_t i = 0; i < infos.size(); ++i)
    for (std::size_t j = i + 1; j < infos.size(); ++j) CHECK(infos[i].key != infos[j].key);
  const auto default_of = [&](const std::string& key) {
    for (const auto& i : infos)
      if (i.key == key) return i.default_text;
    return std::string("?");
  };
  CHECK(default_of("solver.theta") == format_number(WilsonOptions{}.theta));
  CHECK(default_of("solver.newmark_beta") == format_number(NewmarkOptions{}.beta));
  CHECK(default_of("bridge.mass_per_length") == format_number(BeamSpec{}.mass_per_length));
  CHECK(default_of("psd.n_fft") == std::to_string(PsdSettings{}.n_fft));
  // The scenario of no keys is the seed study's half car (the preset), Wilson, smooth road.
  const Scenario s = read_scenario(Config());
  REQUIRE(vehicle_of(s) != nullptr);
  CHECK(vehicle_of(s)->axles.size() == 2);
  CHECK(vehicle_of(s)->axles.front().offset == 2.75);
  CHECK(std::holds_alternative<WilsonOptions>(s.solver.integrator));
  CHECK(std::holds_alternative<SmoothRoadSource>(s.road.source));
}

TEST_CASE("config: a removed key says why, from the command line and from a file", "[io]") {
  CHECK_THROWS_WITH(Config::from_sources(std::nullopt, {{"study.bootstrap", "200"}}),
                    Catch::StartsWith("study.bootstrap") &&
                        Catch::Contains("was removed") && Catch::Contains("study.false_detection"));
  const std::string path = "config_test_removed_key.ini";
  {
    std::ofstream out(path);
    out << "[study]\nbootstrap = 200\n";
  }
  CHECK_THROWS_WITH(Config::from_sources(path, {}),
                    Catch::StartsWith("study.bootstrap") && Catch::Contains("was removed"));
  std::remove(path.c_str());
  CHECK(removed_key_reason("study.target_auc").empty());
}

TEST_CASE("config: hexadecimal, trailing separators and wrapping integers are refused", "[io]") {
  CHECK_THAT(error_of("bridge.youngs_modulus", "0x1p35"),
             Catch::Contains("hexadecimal is not read"));
  CHECK_THAT(error_of("bridge.youngs_modulus", "-0X10"), Catch::Contains("hexadecimal"));
  CHECK_THAT(error_of("bridge.elements_per_span", "0xF"), Catch::Contains("integer"));
  CHECK_THAT(error_of("bridge.spans", "15,"), Catch::Contains("empty item"));
  CHECK_THAT(error_of("bridge.damping_modes", "1,4294967298"),
             Catch::Contains("two different mode numbers"));
  CHECK(error_of("bridge.youngs_modulus", "3.5e10").empty());
  CHECK(is_hexadecimal(" 0xF "));
  CHECK_FALSE(is_hexadecimal("3.5e10x"));
  CHECK_FALSE(as_finite_number("0x10"));
}
