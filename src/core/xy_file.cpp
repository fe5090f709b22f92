#include "vbi/core/xy_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <vector>

#include "vbi/core/data_file.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"

namespace vbi {

namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits "a,b" into its two trimmed fields; false if the line does not have exactly two.
bool split_pair(std::string_view line, std::string_view& first, std::string_view& second) {
  const std::size_t comma = line.find(',');
  if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos) {
    return false;
  }
  first = trim(line.substr(0, comma));
  second = trim(line.substr(comma + 1));
  return true;
}

/// Locale-independent parse of the whole field.
bool parse_double(std::string_view field, double& value) {
  if (field.empty()) return false;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  return result.ec == std::errc() && result.ptr == field.data() + field.size();
}

}  // namespace

XyData read_xy_file(const std::string& path, const std::string& x_name, const std::string& y_name) {
  const std::string expected = x_name + "," + y_name;
  if (const std::string problem = data_file_problem(path, std::uintmax_t{1} << 30);
      !problem.empty())
    throw XyFileError(problem);

  std::ifstream in(path);
  if (!in) throw XyFileError("cannot open the file (missing or unreadable)");
  const auto fail = [&](std::size_t line, const std::string& what) {
    throw XyFileError("line " + std::to_string(line) + ": " + what);
  };

  std::string line;
  std::size_t line_number = 0;
  if (!std::getline(in, line)) fail(1, "the file is empty; expected the header '" + expected + "'");
  ++line_number;
  std::string_view header = line;
  if (header.substr(0, 3) == "\xEF\xBB\xBF") header.remove_prefix(3);  // UTF-8 byte-order mark
  std::string_view h1, h2;
  if (!split_pair(header, h1, h2) || h1 != x_name || h2 != y_name) {
    fail(1, "the header is '" + std::string(trim(header)) + "', expected '" + expected + "'");
  }

  std::vector<double> xs;
  std::vector<double> rs;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    std::string_view fx, fr;
    if (!split_pair(content, fx, fr)) {
      fail(line_number, "expected two comma-separated numbers '" + expected + "', got '" +
                            std::string(content) + "'");
    }
    double x = 0.0;
    double r = 0.0;
    if (!parse_double(fx, x))
      fail(line_number, x_name + " '" + std::string(fx) + "' is not a number");
    if (!parse_double(fr, r))
      fail(line_number, y_name + " '" + std::string(fr) + "' is not a number");
    if (!std::isfinite(x)) fail(line_number, x_name + " '" + std::string(fx) + "' is not finite");
    if (!std::isfinite(r)) fail(line_number, y_name + " '" + std::string(fr) + "' is not finite");
    if (!xs.empty() && !(x > xs.back())) {
      fail(line_number, x_name + " = " + format_number(x) + " is not greater than the previous " +
                            x_name + " = " + format_number(xs.back()) +
                            " (x must increase strictly)");
    }
    xs.push_back(x);
    rs.push_back(r);
  }
  if (in.bad()) fail(line_number, "read error");

  return {std::move(xs), std::move(rs)};
}

}  // namespace vbi
