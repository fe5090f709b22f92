// Bridge property sets (bridge.preset, bridge.table; io/bridge_table.hpp).
#include <catch2/catch.hpp>
#include <fstream>

#include "vbi/core/error.hpp"
#include "vbi/io/bridge_table.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;

TEST_CASE("the shipped table holds the seed bridge and the Li (2006) T-beams", "[io][bridges]") {
  const auto& table = builtin_bridge_presets();
  REQUIRE(table.size() >= 8);
  const BridgePreset* seed = nullptr;
  for (const BridgePreset& b : table)
    if (b.name == "tbeam_15m") seed = &b;
  REQUIRE(seed != nullptr);
  // The defaults of the bridge keys are exactly the 15 m entry.
  const BeamSpec defaults;
  CHECK(seed->span_lengths == defaults.span_lengths);
  CHECK(seed->youngs_modulus == defaults.youngs_modulus);
  CHECK(seed->second_moment_of_area == defaults.second_moment_of_area);
  CHECK(seed->mass_per_length == defaults.mass_per_length);
  for (const BridgePreset& b : table)
    if (b.name == "tbeam_2x15m") CHECK(b.span_lengths == std::vector<double>{15, 15});
}

TEST_CASE("bridge.preset sets spans and section, explicit keys override it", "[io][bridges]") {
  Config c;
  c.set("bridge.preset", "tbeam_21m");
  RunSpec p = read_parameters(c);
  CHECK(p.beam.span_lengths == std::vector<double>{21});
  CHECK(p.beam.second_moment_of_area == 1.4470);
  CHECK(p.beam.mass_per_length == 39375);
  c.set("bridge.spans", "25");
  p = read_parameters(c);
  CHECK(p.beam.span_lengths == std::vector<double>{25});
  CHECK(p.beam.mass_per_length == 39375);
  // run.json reports the values used, not the keys' defaults.
  bool reported = false;
  for (const auto& [key, value] : resolved_keys(c))
    if (key == "bridge.mass_per_length") reported = value == "39375";
  CHECK(reported);
}

TEST_CASE("a user's bridge table: read, searched first, bad rows refused with the line",
          "[io][bridges]") {
  const std::string path = "bridge_table_test.csv";
  {
    std::ofstream out(path);
    out << "name,spans_m,youngs_modulus_pa,second_moment_of_area_m4,mass_per_length_kg_per_m,"
           "source\n"
        << "mine,20;25,3e10,0.9,30000,\"measured, 2026\"\n";
  }
  Config c;
  c.set("bridge.table", path);
  c.set("bridge.preset", "mine");
  const RunSpec p = read_parameters(c);
  CHECK(p.beam.span_lengths == std::vector<double>{20, 25});
  CHECK(p.beam.youngs_modulus == 3e10);
  const auto refused = [](const std::string& text) {
    try {
      parse_bridge_table(text, "t.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string header =
      "name,spans_m,youngs_modulus_pa,second_moment_of_area_m4,mass_per_length_kg_per_m,source\n";
  CHECK_THAT(refused("name,spans\n"), Catch::Contains("line 1"));
  CHECK_THAT(refused(header + "a,15,3e10,-1,100,x\n"), Catch::Contains("line 2"));
  CHECK_THAT(refused(header + "a,15,3e10,1,100,x\na,16,3e10,1,100,y\n"),
             Catch::Contains("used twice"));
  CHECK_THAT(refused(header + "a,15,3e10,1,100\n"), Catch::Contains("6 fields"));
  std::remove(path.c_str());
}
