#include "vbi/core/error.hpp"

#include "vbi/core/number_format.hpp"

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
  char buffer[max_shortest_length];
  return std::string(buffer, write_shortest(buffer, value));
}

}  // namespace vbi
