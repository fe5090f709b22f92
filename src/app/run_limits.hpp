#pragma once
// Refusing a run that cannot fit before anything is built (analysis/run_estimate.hpp), with the
// estimate in the message and the key to change.
#include "command_line.hpp"
#include "vbi/analysis/run_estimate.hpp"

namespace vbi::app {

/// Throws InputError when `scenario` (times `copies` bridges, for an ensemble's damping levels
/// and threads) is estimated above cl.max_memory_bytes.
void check_run_fits(const CommandLine& cl, const Scenario& scenario, double bridge_copies = 1.0,
                    double history_copies = 1.0);

}  // namespace vbi::app
