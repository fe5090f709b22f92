#include "vbi/core/number_format.hpp"

#include <charconv>

namespace vbi {

// max_shortest_length characters hold every text std::to_chars's shortest form writes, so its
// only error (std::errc::value_too_large) cannot occur and `ptr` is always the end of the text.
char* write_shortest(char* first, double value) {
  return std::to_chars(first, first + max_shortest_length, value).ptr;
}

}  // namespace vbi
