#include "vbi/io/bridge_table.hpp"

#include <fstream>
#include <sstream>

#include "bridge_table_data.hpp"
#include "vbi/core/data_file.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/parameter_list.hpp"

namespace vbi {
namespace {

/// Splits one CSV line into fields; a field in double quotes may hold commas.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      fields.emplace_back();
    else if (c != '\r')
      fields.back() += c;
  }
  return fields;
}

const char* const header =
    "name,spans_m,youngs_modulus_pa,second_moment_of_area_m4,mass_per_length_kg_per_m,source";

}  // namespace

std::vector<BridgePreset> parse_bridge_table(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  const auto fail = [&](const std::string& what) {
    throw InputError(origin, "", "line " + std::to_string(number) + ": " + what);
  };
  ++number;
  if (!std::getline(in, line) || trim(line) != header)
    fail(std::string("expected the header '") + header + "'");
  std::vector<BridgePreset> table;
  while (std::getline(in, line)) {
    ++number;
    if (trim(line).empty()) continue;
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != 6) fail("expected 6 fields, got " + std::to_string(f.size()));
    BridgePreset p;
    p.name = trim(f[0]);
    if (p.name.empty()) fail("the name is empty");
    for (const BridgePreset& q : table)
      if (q.name == p.name) fail("the name '" + p.name + "' is used twice");
    const auto positive = [&](const std::string& field, const char* what) {
      const std::optional<double> v = as_number(trim(field));
      if (!v || !(*v > 0.0)) fail(std::string(what) + " '" + field + "' must be a number > 0");
      return *v;
    };
    std::stringstream spans(f[1]);
    std::string span;
    while (std::getline(spans, span, ';')) p.span_lengths.push_back(positive(span, "span"));
    if (p.span_lengths.empty()) fail("no span length");
    p.youngs_modulus = positive(f[2], "youngs_modulus_pa");
    p.second_moment_of_area = positive(f[3], "second_moment_of_area_m4");
    p.mass_per_length = positive(f[4], "mass_per_length_kg_per_m");
    p.source = trim(f[5]);
    table.push_back(std::move(p));
  }
  return table;
}

const std::vector<BridgePreset>& builtin_bridge_presets() {
  static const std::vector<BridgePreset> table =
      parse_bridge_table(builtin_bridge_table_csv, "data/bridges.csv");
  return table;
}

std::vector<BridgePreset> read_bridge_table(const std::string& key, const std::string& path) {
  if (const std::string problem = data_file_problem(path, std::uintmax_t{16} << 20);
      !problem.empty())
    throw InputError(key, path, problem);
  std::ifstream in(path);
  if (!in) throw InputError(key, path, "cannot open the file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_bridge_table(text.str(), path);
  } catch (const InputError& e) {
    throw InputError(key, path, e.what());
  }
}

}  // namespace vbi
