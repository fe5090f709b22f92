#pragma once
/// \file
/// The configuration as the user wrote it: `section.key = value` from an INI file and
/// `--section.key VALUE` command-line overrides (the command line wins), read through ONE
/// Boost.Program_options description of the declared keys (io/parameters). Values are kept as
/// text; io/parameters parses them into typed fields. Each key remembers where it was given
/// (file and line), so that an error about it can say so; a file named in a config file is taken
/// from that file's folder.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vbi/core/error.hpp"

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

  /// "FILE:LINE" of a key read from a config file; empty for one from the command line or set().
  std::string location(const std::string& key) const;
  /// `error` with the file and line of its key in front ("examples/a.ini:12: bridge.spans =
  /// ..."), or as it is when its key was not read from a file.
  InputError located(const InputError& error) const;

 private:
  struct Origin {
    std::string file;  ///< the config file as named
    int line = 0;      ///< 1-based
  };
  std::map<std::string, std::string> values_;
  std::map<std::string, Origin> origins_;  ///< of the keys read from a file
};

}  // namespace vbi
