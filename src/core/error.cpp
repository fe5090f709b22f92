#include "vbi/core/error.hpp"

#include <charconv>

namespace vbi {

std::string printable(const std::string& text, std::size_t max_length) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    if (out.size() >= max_length) break;
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  if (out.size() >= max_length && text.size() > max_length)
    out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace vbi
