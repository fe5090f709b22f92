#pragma once
// What an InputError says, for tests of bad input (test support only).
#include <string>

#include "vbi/core/error.hpp"

namespace vbi::test {

/// The key of the InputError f throws, or "" if it throws none.
template <class F>
std::string input_error_key(F&& f) {
  try {
    f();
  } catch (const vbi::InputError& e) {
    return e.key();
  }
  return "";
}

/// The message of the InputError f throws, or "" if it throws none.
template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const vbi::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vbi::test
