#pragma once
/// \file
/// Parameters declared once (in the spirit of deal.II's ParameterHandler::add_parameter and MFEM's
/// OptionsParser::AddOption): each key is bound to a typed field, with its unit, range and help,
/// in one declaration; the field's initial value is the default. Setting a key parses the text
/// straight into the field and checks the range there, throwing the one-line InputError naming
/// the key, the value and what is allowed. --help and the key tables of README.md and
/// docs/interface.md are generated from the declarations (ParameterInfo).

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vbi/core/text.hpp"

namespace vbi {

/// What --help and the key tables show of a key.
struct ParameterInfo {
  std::string key;           ///< section.name
  std::string unit;          ///< e.g. "m/s"; empty for dimensionless or text
  std::string default_text;  ///< the default as text; empty = none
  std::string allowed;       ///< the range or the choices, e.g. "> 0", "wilson | newmark | ida"
  std::string help;
  /// The value names a file: a relative path in a config file is taken from that file's folder
  /// (io/config), one on the command line from the working directory.
  bool is_file_path = false;
  /// Reading the key sets other keys' values (bridge.preset sets the beam's): the keys declared
  /// after it that are given must be read after it, so that they win (a study cell re-reads
  /// them).
  bool sets_other_keys = false;
};

/// A closed or open interval for numbers.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself excluded
  bool max_open = false;  ///< max itself excluded
  bool contains(double x) const;
  std::string describe() const;  ///< "> 0", ">= 0", "0 .. 1", "[0, 1)", "" for any
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Range at_least(double m) { return {m, std::numeric_limits<double>::infinity()}; }
};

class ParameterList {
 public:
  using Parser = std::function<void(const std::string& text)>;  ///< throws InputError
  using Printer = std::function<std::string()>;                 ///< the current value as text
  /// Typed access to a number key (a study's axes and draws set numbers without a text round
  /// trip): `set` checks the value as the text parser does and stores it, throwing InputError;
  /// `get` gives the current value, or nothing where the key is unset (an optional, an empty or
  /// longer list).
  struct NumberAccess {
    std::function<void(double value)> set;
    std::function<std::optional<double>()> get;
  };

  /// The general form: `parse` reads the text into the bound field, `print` gives its current
  /// value (the default text is taken from it now; an empty text means "no default").
  void declare(ParameterInfo info, Parser parse, const Printer& print);
  /// The same, for a key that also takes a number directly.
  void declare(ParameterInfo info, Parser parse, const Printer& print, NumberAccess number);

  void add(const std::string& key, double& field, const std::string& unit, const std::string& help,
           Range range = {});
  void add(const std::string& key, int& field, const std::string& unit, const std::string& help,
           Range range = {});
  void add(const std::string& key, std::size_t& field, const std::string& unit,
           const std::string& help, Range range = {});
  void add(const std::string& key, bool& field, const std::string& help);
  /// Free text; empty text = unset.
  void add(const std::string& key, std::string& field, const std::string& help);
  /// A file name (ParameterInfo::is_file_path); empty text = unset.
  void add_file(const std::string& key, std::string& field, const std::string& help);
  /// A number that may be left unset (then `default_text` describes what applies).
  void add(const std::string& key, std::optional<double>& field, const std::string& unit,
           const std::string& help, Range range, const std::string& default_text);
  /// A comma list of numbers, each in `each`; at least `min_count` of them.
  void add(const std::string& key, std::vector<double>& field, const std::string& unit,
           const std::string& help, Range each = {}, std::size_t min_count = 0);
  /// A comma list of words; each one of `choices` unless that is empty.
  void add(const std::string& key, std::vector<std::string>& field, const std::string& help,
           const std::vector<std::string>& choices = {});
  /// One word out of `choices`.
  void add_choice(const std::string& key, std::string& field, const std::string& help,
                  const std::vector<std::string>& choices);

  /// Parses `text` into the field bound to `key`. Throws InputError for an unknown key or a
  /// value the declaration refuses.
  void set(const std::string& key, const std::string& text);
  /// Sets the number key `key` to `value`, checked as its text would be (InputError otherwise):
  /// a real key takes it as it is, an integer key only an integer, a list key a list of one.
  /// Throws InputError naming the key if `key` is unknown or takes no number.
  void set_number(const std::string& key, double value);
  /// The current value of the number key `key`; nothing where it is unset or takes no number.
  std::optional<double> number(const std::string& key) const;
  /// Whether `key` takes a number directly (set_number).
  bool takes_number(const std::string& key) const;
  bool is_declared(const std::string& key) const;
  const std::vector<ParameterInfo>& infos() const { return infos_; }
  /// Every key with a value (given or default), as text, in declaration order.
  std::vector<std::pair<std::string, std::string>> values() const;

 private:
  std::vector<ParameterInfo> infos_;
  std::vector<Parser> parsers_;
  std::vector<Printer> printers_;
  std::vector<NumberAccess> numbers_;  ///< empty functions for a key that takes no number
  std::size_t index_of(const std::string& key) const;  ///< infos_.size() for an unknown key
};

/// Parses the whole of `text` as a finite number / integer; throws InputError(key, text, ...).
/// (The key-free forms, trim, as_finite_number and as_number, are in core/text.hpp.)
double parse_number(const std::string& key, const std::string& text);
long parse_integer(const std::string& key, const std::string& text);
/// Splits a comma list into trimmed items; an empty item is an InputError.
std::vector<std::string> split_list(const std::string& key, const std::string& text);

}  // namespace vbi
