// The configuration and the parameter declarations: sources, precedence, typed parsing with the
// range checked at the declaration, and errors that name a real key.
#include "vbi/io/config.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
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
  const RunSpec p = read_parameters(config);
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
  // The key named after the file and line it is on.
  CHECK_THROWS_WITH(Config::from_sources(path, {}), Catch::StartsWith(path + ":2: bridge.spanz"));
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
                    Catch::StartsWith(path + ":2: study.bootstrap") &&
                        Catch::Contains("was removed"));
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

namespace {

/// A config file at `path` with `text` (its folder made).
void write_file(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
}

/// The message of the InputError `f` throws (empty: none).
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("config file errors give the file and line, and the nearest key", "[io][config]") {
  const std::string dir = "config_test_lines";
  std::filesystem::remove_all(dir);
  const std::string file = dir + "/a.ini";
  const auto error_of_file = [&](const std::string& text) {
    write_file(file, text);
    return message_of([&] { Config::from_sources(file, {}); });
  };
  // A section typo: the section named, not the file as the value.
  CHECK(error_of_file("# bridge\n[bridg]\nspans = 15\n") ==
        file + ":3: bridg.spans: unknown key: vbi has no section [bridg]; did you mean [bridge]? "
               "(vbi --help lists the keys)");
  CHECK(error_of_file("[bridge]\nspans = 15\n\nspnas = 15\n") ==
        file + ":4: bridge.spnas: unknown key; did you mean bridge.spans? (vbi --help lists the "
               "keys)");
  CHECK(error_of_file("[bridge]\nspans = 15\nspans = 16\n") ==
        file + ":3: bridge.spans: given twice in the config file (first at line 2)");
  CHECK(error_of_file("[bridge]\nspans 15\n") ==
        "--config = '" + file +
            "': line 2, 'spans 15': expected name = value, [section] or a # comment");
  CHECK_THAT(error_of_file("[study]\nbootstrap = 100\n"),
             Catch::StartsWith(file + ":2: study.bootstrap: was removed"));

  // A value refused later, when the keys are read or the library checks them: the same location.
  write_file(file, "[bridge]\nspans = 15\n# the deck\nyoungs_modulus = -1\ndamage = 10:20:0.5\n");
  const Config config = Config::from_sources(file, {});
  CHECK(config.location("bridge.youngs_modulus") == file + ":4");
  CHECK(message_of([&] { with_key_locations(config, [&] { return read_scenario(config); }); }) ==
        file + ":4: bridge.youngs_modulus = '-1': must be > 0 [Pa]");
  // A SpecError of the library (damage beyond the bridge), named by its key and located.
  const Config damage_beyond = Config::from_sources(file, {{"bridge.youngs_modulus", "3.5e10"}});
  CHECK_THAT(
      message_of([&] { with_key_locations(damage_beyond, [&] { return read_scenario(damage_beyond); }); }),
      Catch::StartsWith(file + ":5: bridge.damage") && Catch::Contains("within [0, 15] m"));
  // The command line wins and is not given a line.
  CHECK(damage_beyond.location("bridge.youngs_modulus").empty());
  CHECK(message_of([&] {
          const Config c = Config::from_sources(file, {{"bridge.youngs_modulus", "-2"}});
          with_key_locations(c, [&] { return read_scenario(c); });
        }) == "bridge.youngs_modulus = '-2': must be > 0 [Pa]");
  std::filesystem::remove_all(dir);
}

TEST_CASE("a file named in a config file is taken from that file's folder", "[io][config]") {
  const std::string dir = "config_test_paths";
  std::filesystem::remove_all(dir);
  write_file(dir + "/roads/measured.csv", "x_m,elevation_m\n-100,0\n100,0.001\n");
  write_file(dir + "/study.ini",
             "[road]\nprofile = file\nfile = roads/measured.csv\n[study.axis]\n"
             "vehicle.file = v1.ini | /abs/v2.ini\n");
  const Config c = Config::from_sources(dir + "/study.ini", {});
  CHECK(c.text("road.file") == dir + "/roads/measured.csv");
  CHECK(c.text("study.axis.vehicle.file") == dir + "/v1.ini | /abs/v2.ini");
  // On the command line a path is the working directory's.
  CHECK(Config::from_sources(dir + "/study.ini", {{"road.file", "roads/measured.csv"}})
            .text("road.file") == "roads/measured.csv");
  // A path written from the working directory, as before: refused with what to write instead.
  write_file(dir + "/old.ini", "[road]\nprofile = file\nfile = " + dir + "/roads/measured.csv\n");
  CHECK(message_of([&] { Config::from_sources(dir + "/old.ini", {}); }) ==
        dir + "/old.ini:3: road.file = '" + dir +
            "/roads/measured.csv': no such file beside the config file (" + dir + "/" + dir +
            "/roads/measured.csv): a path in a config file is taken from that file's folder; "
            "write it from there, e.g. roads/measured.csv");
  std::filesystem::remove_all(dir);
}

TEST_CASE("list syntax: a hint where a list is written wrongly", "[io][config]") {
  CHECK(error_of("bridge.youngs_modulus", "3e10, 4e10") ==
        "bridge.youngs_modulus = '3e10, 4e10': must be a finite number (one value, not a list)");
  CHECK(error_of("bridge.spans", "15 | 15") ==
        "bridge.spans = '15 | 15': must be a comma list of finite numbers: separate the values "
        "with ',' (e.g. 15, 15)");
  CHECK(error_of("bridge.spans", "15x, 15") ==
        "bridge.spans = '15x, 15': must be a comma list of finite numbers");
}
