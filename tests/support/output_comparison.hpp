#pragma once
// Outputs compared with a stated tolerance (test support only), the rule of tests/golden/README.md
// and docs/testing.md: text fields and integers exactly; a real number within its column's
// stated relative tolerance of the largest |value| of that column. The column's largest value is the signal's scale, so the
// tolerance is an absolute one in the column's unit: rounding differences between builds are a
// fraction of that scale, not of each value (a value near a zero crossing has no significant
// digits of its own to keep).
//
// A column is a CSV column (by header name) or, in JSON, every number under the same path with the
// array indices dropped (groups[].indicators.axle1_acc_rms.levels[].median: one indicator, one
// unit). A column is integer if each of its numbers is written as an integer in the reference.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vbi::test {

/// What a comparison found: the differences beyond the tolerance (the first few, for the message)
/// and the largest difference of a real number relative to its column's scale (for the record).
struct OutputComparison {
  long n_differences = 0;
  std::vector<std::string> first_differences;
  double largest_relative = 0.0;  ///< max |actual - expected| / column scale over real numbers
  std::string largest_where;

  bool same() const { return n_differences == 0; }
  void differ(const std::string& where) {
    if (first_differences.size() < 8) first_differences.push_back(where);
    ++n_differences;
  }
  std::string report() const {
    std::ostringstream s;
    s << n_differences << " difference(s) beyond the tolerance";
    for (const std::string& d : first_differences) s << "\n  " << d;
    s << "\nlargest relative difference " << largest_relative << " at " << largest_where;
    return s.str();
  }
};

namespace detail {
inline bool parse_real(const std::string& field, double& value);
}

/// Relative tolerances by column, e.g. "*_acc 2e-2, * 1e-6": the first pattern that matches a
/// column's name (a '*' matches any run of characters) gives the column's tolerance.
class ColumnTolerances {
 public:
  ColumnTolerances(double relative) : rules_{{"*", relative}} {}  // NOLINT: one for every column

  /// Reads "PATTERN RELATIVE, PATTERN RELATIVE, ..." (at most one '*' a pattern); throws
  /// std::invalid_argument.
  static ColumnTolerances parse(const std::string& text) {
    ColumnTolerances tolerances(0.0);
    tolerances.rules_.clear();
    std::istringstream rules(text);
    std::string rule;
    while (std::getline(rules, rule, ',')) {
      std::istringstream words(rule);
      std::string pattern, number, rest;
      double relative = 0.0;
      if (!(words >> pattern >> number) || (words >> rest) ||
          !detail::parse_real(number, relative) || relative < 0.0 ||
          std::count(pattern.begin(), pattern.end(), '*') > 1)
        throw std::invalid_argument("not 'PATTERN RELATIVE': '" + rule + "'");
      tolerances.rules_.push_back({pattern, relative});
    }
    const std::size_t last = text.find_last_not_of(" \t");
    if (tolerances.rules_.empty() || text[last] == ',')
      throw std::invalid_argument("not 'PATTERN RELATIVE, ...': '" + text + "'");
    return tolerances;
  }

  /// The tolerance of a column; throws std::invalid_argument if no pattern matches it.
  double of(const std::string& column) const {
    for (const auto& [pattern, relative] : rules_)
      if (matches(pattern, column)) return relative;
    throw std::invalid_argument("no tolerance is stated for column " + column);
  }

  /// The largest tolerance stated.
  double largest() const {
    double largest = 0.0;
    for (const auto& rule : rules_) largest = std::max(largest, rule.second);
    return largest;
  }

 private:
  static bool matches(const std::string& pattern, const std::string& name) {
    const std::size_t star = pattern.find('*');
    if (star == std::string::npos) return pattern == name;
    const std::string head = pattern.substr(0, star);
    const std::string tail = pattern.substr(star + 1);
    if (name.size() < head.size() + tail.size()) return false;
    return name.compare(0, head.size(), head) == 0 &&
           name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  }

  std::vector<std::pair<std::string, double>> rules_;
};

namespace detail {

/// The number a field holds if the whole field is one finite number (strtod's grammar).
inline bool parse_real(const std::string& field, double& value) {
  if (field.empty() || std::isspace(static_cast<unsigned char>(field.front()))) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno == 0 && std::isfinite(value);
}

inline bool written_as_integer(const std::string& field) {
  const std::size_t first = field.front() == '-' || field.front() == '+' ? 1 : 0;
  return first < field.size() &&
         std::all_of(field.begin() + static_cast<std::ptrdiff_t>(first), field.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

/// Compares one real number of a column whose scale (largest reference |value|) is `scale`.
inline void compare_real(double expected, double actual, double scale, double relative,
                         const std::string& where, OutputComparison& result) {
  const double difference = std::abs(actual - expected);
  const double measured = scale > 0.0 ? difference / scale : (difference > 0.0 ? INFINITY : 0.0);
  if (measured > result.largest_relative) {
    result.largest_relative = measured;
    result.largest_where = where;
  }
  if (!(difference <= relative * scale)) {
    std::ostringstream s;
    s.precision(17);
    s << where << ": expected " << expected << ", got " << actual << " (difference " << difference
      << ", tolerance " << relative * scale << ")";
    result.differ(s.str());
  }
}

inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

using CsvColumns = std::vector<std::pair<std::string, std::vector<std::string>>>;

inline CsvColumns csv_columns(const std::string& text) {
  CsvColumns columns;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csv_fields(line);
    if (header) {
      for (const std::string& name : fields) columns.push_back({name, {}});
      header = false;
      continue;
    }
    // A row wider or narrower than the header keeps its shape: the missing fields as "<none>",
    // the extra ones in columns of their own.
    for (std::size_t j = columns.size(); j < fields.size(); ++j)
      columns.push_back(
          {"<field " + std::to_string(j + 1) + ">",
           std::vector<std::string>(columns.empty() ? 0 : columns[0].second.size(), "<none>")});
    for (std::size_t j = 0; j < columns.size(); ++j)
      columns[j].second.push_back(j < fields.size() ? fields[j] : "<none>");
  }
  return columns;
}

/// One column of the reference against the same column of the output.
inline void compare_column(const std::string& name, const std::vector<std::string>& expected,
                           const std::vector<std::string>& actual, double relative,
                           OutputComparison& result) {
  if (expected.size() != actual.size()) {
    result.differ("column " + name + ": " + std::to_string(expected.size()) + " rows expected, " +
                  std::to_string(actual.size()) + " written");
    return;
  }
  bool integer = true;
  double scale = 0.0, value = 0.0;
  for (const std::string& field : expected)
    if (parse_real(field, value)) {
      integer = integer && written_as_integer(field);
      scale = std::max(scale, std::abs(value));
    }
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::string where = "column " + name + ", row " + std::to_string(i + 1);
    double e = 0.0, a = 0.0;
    if (integer || !parse_real(expected[i], e)) {
      if (actual[i] != expected[i])
        result.differ(where + ": expected \"" + expected[i] + "\", got \"" + actual[i] + "\"");
    } else if (!parse_real(actual[i], a)) {
      result.differ(where + ": expected " + expected[i] + ", got \"" + actual[i] + "\"");
    } else {
      compare_real(e, a, scale, relative, where, result);
    }
  }
}

inline void json_scales(const nlohmann::ordered_json& value, const std::string& path,
                        std::map<std::string, double>& scales) {
  if (value.is_object()) {
    for (const auto& [key, member] : value.items()) json_scales(member, path + "." + key, scales);
  } else if (value.is_array()) {
    for (const auto& element : value) json_scales(element, path + "[]", scales);
  } else if (value.is_number_float()) {
    double& scale = scales[path];
    scale = std::max(scale, std::abs(value.get<double>()));
  }
}

inline void compare_json(const nlohmann::ordered_json& expected,
                         const nlohmann::ordered_json& actual, const std::string& column,
                         const std::string& where, const std::map<std::string, double>& scales,
                         const ColumnTolerances& tolerances, OutputComparison& result) {
  if (expected.is_number_float() && actual.is_number()) {
    compare_real(expected.get<double>(), actual.get<double>(), scales.at(column),
                 tolerances.of(column), where, result);
  } else if (expected.type() != actual.type()) {
    result.differ(where + ": expected " + expected.dump() + ", got " + actual.dump());
  } else if (expected.is_object()) {
    auto e = expected.begin();
    auto a = actual.begin();
    for (; e != expected.end() && a != actual.end(); ++e, ++a) {
      if (e.key() != a.key()) {
        result.differ(where + ": member \"" + e.key() + "\" expected, \"" + a.key() + "\" written");
        return;
      }
      compare_json(e.value(), a.value(), column + "." + e.key(), where + "." + e.key(), scales,
                   tolerances, result);
    }
    if (expected.size() != actual.size())
      result.differ(where + ": " + std::to_string(expected.size()) + " members expected, " +
                    std::to_string(actual.size()) + " written");
  } else if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      result.differ(where + ": " + std::to_string(expected.size()) + " elements expected, " +
                    std::to_string(actual.size()) + " written");
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i)
      compare_json(expected[i], actual[i], column + "[]", where + "[" + std::to_string(i) + "]",
                   scales, tolerances, result);
  } else if (expected != actual) {  // strings, integers, booleans, null: exactly
    result.differ(where + ": expected " + expected.dump() + ", got " + actual.dump());
  }
}

}  // namespace detail

/// A CSV output against its reference, column by column (the header's names; a column's
/// tolerance is the one `tolerances` gives its name). With
/// `extra_columns_allowed`, columns the reference does not have are ignored (outputs that gained
/// probes); every reference column must be there.
inline OutputComparison compare_csv(const std::string& expected, const std::string& actual,
                                    const ColumnTolerances& tolerances,
                                    bool extra_columns_allowed = false) {
  OutputComparison result;
  const detail::CsvColumns reference = detail::csv_columns(expected);
  const detail::CsvColumns written = detail::csv_columns(actual);
  if (!extra_columns_allowed) {
    std::vector<std::string> a, b;
    for (const auto& column : reference) a.push_back(column.first);
    for (const auto& column : written) b.push_back(column.first);
    if (a != b) result.differ("the header differs from the reference's");
  }
  for (const auto& [name, values] : reference) {
    const auto found = std::find_if(written.begin(), written.end(),
                                    [&](const auto& column) { return column.first == name; });
    if (found == written.end())
      result.differ("column " + name + " is missing");
    else
      detail::compare_column(name, values, found->second, tolerances.of(name), result);
  }
  return result;
}

/// A JSON output against its reference: the same members in the same order, strings, integers,
/// booleans and null exactly, real numbers within the tolerance of their column (its path with
/// the array indices dropped, e.g. ".groups[].reference_f1_hz") relative to the column's scale.
inline OutputComparison compare_json(const std::string& expected, const std::string& actual,
                                     const ColumnTolerances& tolerances) {
  OutputComparison result;
  const auto e = nlohmann::ordered_json::parse(expected, nullptr, false);
  const auto a = nlohmann::ordered_json::parse(actual, nullptr, false);
  if (e.is_discarded() || a.is_discarded()) {
    result.differ(e.is_discarded() ? "the reference is not JSON" : "the output is not JSON");
    return result;
  }
  std::map<std::string, double> scales;
  detail::json_scales(e, "", scales);
  detail::compare_json(e, a, "", "", scales, tolerances, result);
  return result;
}

}  // namespace vbi::test
