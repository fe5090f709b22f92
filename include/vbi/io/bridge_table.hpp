#pragma once
/// \file
/// Bridge property sets as data (`bridge.preset`): a CSV table, one bridge a row, with the header
/// `name,spans_m,youngs_modulus_pa,second_moment_of_area_m4,mass_per_length_kg_per_m,source`
/// (spans separated by `;`, the source quoted if it holds commas). vbi ships data/bridges.csv
/// (compiled in); `bridge.table` names a user's own file in the same format.

#include <string>
#include <vector>

#include "vbi/core/parameter_list.hpp"
#include "vbi/structure/beam_spec.hpp"

namespace vbi {

struct BridgePreset {
  std::string name;
  std::vector<double> span_lengths;  ///< [m]
  double youngs_modulus = 0.0;       ///< E [Pa]
  double second_moment_of_area = 0.0;  ///< J [m^4]
  double mass_per_length = 0.0;      ///< μ [kg/m]
  std::string source;                ///< where the values come from
};

/// Parses a table's text; `origin` names it in messages. Throws InputError(origin, ...) naming the
/// line and what is wrong (every number > 0, names unique and non-empty).
std::vector<BridgePreset> parse_bridge_table(const std::string& text, const std::string& origin);

/// The table vbi ships (data/bridges.csv).
const std::vector<BridgePreset>& builtin_bridge_presets();

/// Reads a user's table file. Throws InputError(key, path, ...).
std::vector<BridgePreset> read_bridge_table(const std::string& key, const std::string& path);

/// The keys bridge.table and bridge.preset: a table of the user's and the property set applied.
struct BridgeTableKeys {
  std::string file;                ///< bridge.table; empty = vbi's table only
  std::vector<BridgePreset> rows;  ///< its rows
  std::string preset;              ///< the property set applied, empty = none
};

/// Binds bridge.table and bridge.preset to `keys`; the preset sets the spans, E, J and mu of
/// `beam` as it is read (the beam's own keys, declared after it, override it).
void declare_bridge_table_keys(ParameterList& list, BridgeTableKeys& keys, BeamSpec& beam);

}  // namespace vbi
