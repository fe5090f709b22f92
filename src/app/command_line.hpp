#pragma once
// The command line of `vbi`: COMMAND, its own options, and `--section.key VALUE` overrides, all
// through one Boost.Program_options description (the keys come from vbi::config_keys()).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vbi/io/run_limits.hpp"

namespace vbi::app {

struct CommandLine {
  std::string command;  ///< run, study (also given as its old name ensemble), merge, modes ("" for top level)
  bool help = false;
  bool version = false;
  std::string help_keys;  ///< --help-keys=markdown|text: print the key table
  std::optional<std::string> config_file;
  std::map<std::string, std::string> overrides;  ///< section.key -> value
  /// --out; without it the command's own folder (default_out_dir), so that a run and a study
  /// never share one by default.
  std::string out_dir;
  int count = 10;                              ///< modes: how many
  std::string shapes_file;                     ///< modes: where to write the shapes ("" = not)
  int threads = 0;                             ///< ensemble: 0 = all cores
  bool resume = false;                         ///< study
  bool overwrite = false;  ///< study, merge: replace a study already in --out
  /// study --part k/N: the part k (1-based) of N of the global sample indices (i mod N = k - 1).
  int part = 0, n_parts = 0;
  std::string indices;                 ///< study --indices LIST: "0-4,7" (as given)
  std::vector<std::string> folders;    ///< merge: the study folders to merge
  RunLimits limits;  ///< --max-memory GiB, --max-time s: refuse runs estimated above them
};

/// The output folder of `command` without --out: out/run, out/study (and its old name ensemble),
/// out/merge; "out" for any other.
std::string default_out_dir(const std::string& command);

/// Parses argv. Throws vbi::InputError for unknown options or bad values.
CommandLine parse_command_line(int argc, const char* const argv[]);

/// The help text: usage of `command` ("" = top level) and every key with unit, default, meaning.
std::string help_text(const std::string& command);

}  // namespace vbi::app
