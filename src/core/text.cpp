#include "vbi/core/text.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "vbi/core/error.hpp"

namespace vbi {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool is_hexadecimal(const std::string& text) {
  const std::string t = trim(text);
  const std::size_t digits = !t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0;
  return t.size() >= digits + 2 && t[digits] == '0' && (t[digits + 1] == 'x' || t[digits + 1] == 'X');
}

std::optional<double> as_finite_number(const std::string& text) {
  const std::string t = trim(text);
  // strtod reads hexadecimal ("0xF" as 15, "0x1p3" as 8): a config's numbers are decimal.
  if (is_hexadecimal(t)) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<double> as_number(const std::string& text) {
  double x = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), x);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return x;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

std::string join_numbers(const std::vector<double>& values, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? separator : "") + format_number(values[i]);
  return out;
}

}  // namespace vbi
