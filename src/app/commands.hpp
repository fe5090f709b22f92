#pragma once
// The commands of `vbi`; each returns the process exit status and throws vbi::InputError /
// vbi::NumericalError for failures (main() turns those into one line on stderr).

#include "command_line.hpp"

namespace vbi::app {

int run_command(const CommandLine& cl);  ///< dispatch on cl.command
int modes_command(const CommandLine& cl);
int run_crossing_command(const CommandLine& cl);  ///< vbi run
int study_command(const CommandLine& cl);  ///< vbi study (and its old name, vbi ensemble)
int merge_command(const CommandLine& cl);  ///< vbi merge

}  // namespace vbi::app
