#pragma once
// Refusing a run that cannot fit before anything is built (analysis/run_estimate.hpp), with the
// estimate in the message and the key to change.
#include "command_line.hpp"
#include "vbi/analysis/run_estimate.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/io/study_parameters.hpp"

namespace vbi::app {

/// Throws InputError when `scenario` (times `copies` bridges, for an ensemble's damping levels
/// and threads) is estimated above cl.max_memory_bytes or cl.max_seconds.
void check_run_fits(const CommandLine& cl, const Scenario& scenario, double bridge_copies = 1.0,
                    double history_copies = 1.0);

/// The same for a study: its slowest cell, one bridge per structure, one history per thread
/// (cl.threads, 2 when 0).
void check_study_fits(const CommandLine& cl, const StudyInput& input);

/// Throws InputError (naming study.replicates, or ensemble.profiles for the shorthand) when the
/// per-sample values the summary holds (analysis/study_table; the spectra are streamed) alone
/// would exceed cl.max_memory_bytes.
void check_study_results_fit(const CommandLine& cl, const Study& study, const StudyInput& input);

}  // namespace vbi::app
