// The keys bridge.table and bridge.preset (bridge_table.hpp): a property set of vbi's table or
// the user's, applied to the beam as it is read.
#include "vbi/core/error.hpp"
#include "vbi/io/bridge_table.hpp"

namespace vbi {

namespace {

std::vector<std::string> preset_bridge_names(const std::vector<BridgePreset>& table) {
  std::vector<std::string> names;
  for (const BridgePreset& b : table) names.push_back(b.name);
  return names;
}

}  // namespace

void declare_bridge_table_keys(ParameterList& l, BridgeTableKeys& keys, BeamSpec& beam) {
  ParameterInfo table{"bridge.table", "", "", "a CSV file in the format of data/bridges.csv",
                      "your own table of bridge property sets for bridge.preset (searched "
                      "before vbi's)"};
  table.is_file_path = true;
  table.sets_other_keys = true;
  l.declare(
      std::move(table),
      [&keys](const std::string& text) {
        keys.file = trim(text);
        keys.rows = keys.file.empty() ? std::vector<BridgePreset>{}
                                      : read_bridge_table("bridge.table", keys.file);
      },
      [&keys] { return keys.file; });
  {
    std::string names;
    for (const std::string& n : preset_bridge_names(builtin_bridge_presets()))
      names += (names.empty() ? "" : " | ") + n;
    ParameterInfo preset{"bridge.preset", "", "", names + " (or a name of bridge.table)",
                         "a bridge property set: spans, E, J and mu from the table (the keys "
                         "below, if given, override it)"};
    preset.sets_other_keys = true;
    l.declare(
        std::move(preset),
        [&keys, &beam](const std::string& text) {
          const std::string name = trim(text);
          const BridgePreset* found = nullptr;
          const std::vector<BridgePreset>* tables[] = {&keys.rows, &builtin_bridge_presets()};
          for (const auto* table : tables)
            for (const BridgePreset& b : *table)
              if (!found && b.name == name) found = &b;
          if (found == nullptr) {
            std::string known;
            for (const auto* table : tables)
              for (const BridgePreset& b : *table) known += (known.empty() ? "" : ", ") + b.name;
            throw InputError("bridge.preset", text, "is not a bridge preset (" + known + ")");
          }
          keys.preset = found->name;
          beam.span_lengths = found->span_lengths;
          beam.youngs_modulus = found->youngs_modulus;
          beam.second_moment_of_area = found->second_moment_of_area;
          beam.mass_per_length = found->mass_per_length;
        },
        [&keys] { return keys.preset; });
  }
}

}  // namespace vbi
