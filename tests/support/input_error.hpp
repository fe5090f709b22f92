#pragma once
// What a bad-input error says, for tests of bad input (test support only). A SpecError found by
// the library is read as the user sees it: the InputError naming its key (io/parameters).
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi::test {

/// The key of the InputError (or SpecError) f throws, or "" if it throws none.
template <class F>
std::string input_error_key(F&& f) {
  try {
    f();
  } catch (const vbi::InputError& e) {
    return e.key();
  } catch (const vbi::SpecError& e) {
    return e.key();
  }
  return "";
}

/// The message of the InputError (or SpecError, with its key) f throws, or "" if it throws none.
template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const vbi::InputError& e) {
    return e.what();
  } catch (const vbi::SpecError& e) {
    return vbi::with_key(e).what();
  }
  return "";
}

/// Whether f throws a PreconditionError (a programmer error: a library call the keys forbid).
template <class F>
bool throws_precondition_error(F&& f) {
  try {
    f();
  } catch (const vbi::PreconditionError&) {
    return true;
  } catch (...) {
    return false;
  }
  return false;
}

}  // namespace vbi::test
