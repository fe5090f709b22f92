#include "vbi/io/config.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "vbi/core/error.hpp"
#include "vbi/io/scenario.hpp"

using namespace vbi;

TEST_CASE("config: defaults, file, command line wins", "[io]") {
  const std::string path = "config_test_tmp.ini";
  {
    std::ofstream out(path);
    out << "[bridge]\nspans = 10, 12\nelements_per_span = 8\n";
  }
  const Config config = Config::from_sources(path, {{"bridge.elements_per_span", "4"}});
  CHECK(config.number_list("bridge.spans") == std::vector<double>{10, 12});
  CHECK(config.integer("bridge.elements_per_span") == 4);
  CHECK(config.number("bridge.youngs_modulus") == 3.5e10);
  CHECK_FALSE(config.is_explicit("bridge.youngs_modulus"));
  CHECK(config.is_explicit("bridge.spans"));
  std::remove(path.c_str());
}

TEST_CASE("config: bad input names the key", "[io]") {
  CHECK_THROWS_WITH(Config::from_sources(std::string("no_such_file.ini"), {}),
                    Catch::StartsWith("--config"));
  CHECK_THROWS_WITH(Config::from_sources(std::nullopt, {{"bridge.colour", "red"}}),
                    Catch::StartsWith("bridge.colour"));
  Config c;
  c.set("bridge.youngs_modulus", "3.5e10x");
  CHECK_THROWS_WITH(c.number("bridge.youngs_modulus"), Catch::Contains("must be a finite number"));
  c.set("bridge.spans", "15,,3");
  CHECK_THROWS_WITH(c.number_list("bridge.spans"), Catch::StartsWith("bridge.spans"));
  c = Config();
  c.set("bridge.damage", "6:9");
  CHECK_THROWS_WITH(read_beam_spec(c), Catch::StartsWith("bridge.damage"));
  c = Config();
  c.set("bridge.damping_modes", "1");
  CHECK_THROWS_WITH(read_rayleigh_spec(c), Catch::StartsWith("bridge.damping_modes"));
  const std::string path = "config_test_unknown.ini";
  {
    std::ofstream out(path);
    out << "[bridge]\nspanz = 10\n";
  }
  CHECK_THROWS_WITH(Config::from_sources(path, {}), Catch::StartsWith("bridge.spanz"));
  std::remove(path.c_str());
}
