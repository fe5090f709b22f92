#pragma once
/// \file
/// The runtime failures vbi reports: bad input (the user can fix it by changing a key), found
/// while the keys are read (InputError, io/) or by the library on typed specs (SpecError), and
/// numerical failure (a factorisation that fails, a state that stops being finite).
/// Programmer errors (a precondition of a function broken by its caller) are std::logic_error
/// (std::invalid_argument, std::out_of_range) or asserts.

#include <stdexcept>
#include <string>


namespace vbi {

/// `text` fit for a one-line message: control bytes shown as `\xNN`, and cut to `max_length`
/// characters with the full length noted (a 50 MB value or a binary file must not be echoed).
std::string printable(const std::string& text, std::size_t max_length = 200);

/// Bad user input. The message names the key, the offending value and what is allowed, so that the
/// command line can print it as its one line: `bridge.spans = '-3': every span must be > 0 [m]`.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& key, const std::string& value, const std::string& allowed)
      : std::runtime_error(value.empty() ? printable(key) + ": " + printable(allowed, 600)
                                         : printable(key) + " = '" + printable(value) +
                                               "': " + printable(allowed, 600)),
        key_(key) {}
  /// The config key (`section.name`) or the file/folder the problem is about.
  const std::string& key() const { return key_; }
  /// The same error with where its key was given in front: "examples/a.ini:12: " + what().
  InputError at(const std::string& location) const {
    return InputError(location + ": " + what(), key_, Prefixed{});
  }

 private:
  struct Prefixed {};
  InputError(const std::string& message, const std::string& key, Prefixed)
      : std::runtime_error(message), key_(key) {}
  std::string key_;
};

/// A spec value the library refuses, found on typed input (a cross-field invariant, or a run-time
/// limit such as the stable step). It names the parameter by its key, as the key reference spells
/// it (docs/interface.md; each spec documents the keys of its members); io/ rethrows it as an
/// InputError with the config file's line (io::with_key_locations), so a user sees one line.
class SpecError : public std::invalid_argument {
 public:
  SpecError(const std::string& key, const std::string& value, const std::string& allowed)
      : std::invalid_argument(value.empty()
                                  ? printable(allowed, 600)
                                  : "'" + printable(value) + "': " + printable(allowed, 600)),
        key_(key),
        value_(value),
        allowed_(allowed) {}
  /// The key of the refused parameter, as the key reference spells it (docs/interface.md).
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }      ///< the offending value, as text
  const std::string& allowed() const { return allowed_; }  ///< what is allowed

 private:
  std::string key_;
  std::string value_;
  std::string allowed_;
};

/// A broken precondition of a library function or class (a programmer error, not user input: the
/// keys are checked before any of these is called). `subject` names the function or class.
class PreconditionError : public std::invalid_argument {
 public:
  PreconditionError(const std::string& subject, const std::string& value,
                    const std::string& allowed)
      : std::invalid_argument(subject + ": " + (value.empty() ? "" : "'" + value + "': ") +
                              allowed) {}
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

/// Formats a double so that it round-trips: the shortest representation, std::to_chars's text
/// (write_shortest, core/number_format.hpp).
std::string format_number(double value);

}  // namespace vbi
