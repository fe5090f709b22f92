#pragma once
/// \file
/// The configuration as the user wrote it: `section.key = value` from an INI file and
/// `--section.key VALUE` command-line overrides (the command line wins), read through ONE
/// Boost.Program_options description of the declared keys (io/parameters). Values are kept as
/// text; io/parameters parses them into typed fields.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vbi {

/// Why a key that vbi once had is no longer accepted (what replaced it), or empty for any other
/// key: the one line a user sees instead of "unknown key".
std::string removed_key_reason(const std::string& key);

class Config {
 public:
  Config() = default;

  /// Reads `config_file` (if given) and then applies `overrides` (key -> text, from the command
  /// line). Throws InputError for a missing/unreadable file, an unknown key, or a repeated key.
  static Config from_sources(const std::optional<std::string>& config_file,
                             const std::map<std::string, std::string>& overrides);

  /// Sets a key (validation cases, tests). Throws InputError for unknown keys.
  void set(const std::string& key, const std::string& value);
  bool has(const std::string& key) const;                 ///< given in the file or the command line
  const std::string& text(const std::string& key) const;  ///< throws InputError if not given
  /// Every given key with its text, in key order.
  const std::map<std::string, std::string>& given() const { return values_; }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace vbi
