#pragma once
/// \file
/// The configuration: every `section.key` of INTERFACE.md, read from an INI file and from
/// `--section.key VALUE` command-line overrides through ONE Boost.Program_options description
/// (the command line wins). Values are kept as text and converted by typed getters that throw
/// InputError naming the key, the value and what is allowed.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vbi {

/// One documented key: the help text and the default come from this table alone.
struct ConfigKey {
  std::string name;           ///< `section.key`
  std::string default_value;  ///< as text; empty = unset (no default)
  std::string unit;           ///< e.g. "[m]"; empty for dimensionless / text
  std::string meaning;
};

/// The table of every key vbi understands, in help order.
const std::vector<ConfigKey>& config_keys();

class Config {
 public:
  /// Defaults only.
  Config();

  /// Reads `config_file` (if given) and then applies `overrides` (key -> text, from the command
  /// line). Throws InputError for a missing/unreadable file, an unknown key, or a repeated key.
  static Config from_sources(const std::optional<std::string>& config_file,
                             const std::map<std::string, std::string>& overrides);

  bool has(const std::string& key) const;          ///< set, by default or explicitly
  bool is_explicit(const std::string& key) const;  ///< given in the file or on the command line
  const std::string& text(const std::string& key) const;  ///< throws InputError if unset

  double number(const std::string& key) const;                       ///< finite double
  long integer(const std::string& key) const;                        ///< integer
  std::vector<double> number_list(const std::string& key) const;     ///< comma list of doubles
  std::vector<std::string> text_list(const std::string& key) const;  ///< comma list

  /// Sets a key programmatically (validation cases, ensembles). Throws for unknown keys.
  void set(const std::string& key, const std::string& value);

  /// Every key with a value, in table order (for run.json).
  std::vector<std::pair<std::string, std::string>> resolved() const;

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> explicit_;
};

/// Parses a number; throws InputError(key, text, "must be a number") if it is not one, in full.
double parse_number(const std::string& key, const std::string& text);
long parse_integer(const std::string& key, const std::string& text);

}  // namespace vbi
