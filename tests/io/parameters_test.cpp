// The bridge's keys (io/parameters.hpp, bridge_keys): each sets only the bridge, so that a study
// may drive one approach for the cells that differ only in them (analysis/study.hpp).
#include "vbi/io/parameters.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "vbi/io/bridge_table.hpp"

using namespace vbi;

namespace {

/// Every key's value as text (a key without one is left out).
std::map<std::string, std::string> texts_of(RunSpec& p) {
  ParameterList list;
  declare_parameters(list, p);
  std::map<std::string, std::string> texts;
  for (const auto& [k, text] : list.values()) texts[k] = text;
  return texts;
}

/// The text of `k` in `texts`, empty when it has none.
std::string text_of(const std::map<std::string, std::string>& texts, const std::string& k) {
  const auto found = texts.find(k);
  return found == texts.end() ? std::string() : found->second;
}

}  // namespace

TEST_CASE("parameters: a bridge key changes no key but the bridge's", "[io]") {
  const std::filesystem::path profile =
      std::filesystem::temp_directory_path() / "vbi_parameters_test_profile.csv";
  {
    std::ofstream out(profile);
    out << "x_m,factor\n0,1\n7.5,0.8\n15,1\n";
  }
  // A value other than the default for every bridge key: a new bridge key must be given one.
  const std::map<std::string, std::string> other{
      {"bridge.table", std::string(VBI_SOURCE_DIR) + "/data/bridges.csv"},
      {"bridge.preset", builtin_bridge_presets().back().name},
      {"bridge.spans", "12,12"},
      {"bridge.elements_per_span", "12"},
      {"bridge.youngs_modulus", "3.1e10"},
      {"bridge.second_moment_of_area", "2.5"},
      {"bridge.mass_per_length", "9100"},
      {"bridge.damping_ratio", "0.045"},
      {"bridge.damping_modes", "1,3"},
      {"bridge.supports", "0:pinned,15:clamped"},
      {"bridge.damage", "6:8:0.8"},
      {"bridge.mass_damage", "6:8:1.2"},
      {"bridge.stiffness_profile", profile.string()},
      {"bridge.mass_profile", profile.string()},
      {"bridge.support_damage", "1:vertical:0.5"},
  };
  RunSpec defaults;
  const std::map<std::string, std::string> before = texts_of(defaults);
  const std::vector<std::string> bridge = bridge_keys();
  CHECK(bridge.size() == other.size());
  for (const std::string& k : bridge) {
    INFO(k);
    REQUIRE(other.count(k) == 1);
    CHECK(is_bridge_key(k));
    RunSpec p;
    ParameterList list;
    declare_parameters(list, p);
    list.set(k, other.at(k));
    const std::map<std::string, std::string> after = texts_of(p);
    CHECK(text_of(after, k) != text_of(before, k));
    for (const std::string& name : declared_keys())
      if (!is_bridge_key(name)) CHECK(text_of(after, name) == text_of(before, name));
  }
  CHECK_FALSE(is_bridge_key("vehicle.speed"));
  CHECK_FALSE(is_bridge_key("road.class"));
  std::filesystem::remove(profile);
}
