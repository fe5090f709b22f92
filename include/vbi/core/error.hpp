#pragma once
/// \file
/// The two kinds of runtime failure vbi reports: bad input (the user can fix it by changing a key)
/// and numerical failure (a factorisation that fails, a state that stops being finite).
/// Programmer errors are asserts, not exceptions.

#include <stdexcept>
#include <string>

namespace vbi {

/// Bad user input. The message names the key, the offending value and what is allowed, so that the
/// command line can print it as its one line: `bridge.spans = '-3': every span must be > 0 [m]`.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& key, const std::string& value, const std::string& allowed)
      : std::runtime_error(value.empty() ? key + ": " + allowed
                                         : key + " = '" + value + "': " + allowed),
        key_(key) {}
  /// The config key (`section.name`) or the file/folder the problem is about.
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// A numerical failure during a run: a factorisation that is not positive definite, a non-finite
/// state, an integrator that gave up. Carries the time step at which it happened (-1: before the
/// time loop).
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& what, long step = -1, double time = 0.0)
      : std::runtime_error(step < 0 ? what
                                    : what + " (at step " + std::to_string(step) +
                                          ", t = " + std::to_string(time) + " s)"),
        step_(step),
        time_(time) {}
  long step() const { return step_; }    ///< time step index, -1 if before the time loop
  double time() const { return time_; }  ///< [s]

 private:
  long step_;
  double time_;
};

/// Formats a double so that it round-trips (shortest representation, std::to_chars).
std::string format_number(double value);

}  // namespace vbi
