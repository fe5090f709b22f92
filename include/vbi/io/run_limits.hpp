#pragma once
/// \file
/// Refusing a run that cannot fit before anything is built (analysis/run_estimate.hpp), with the
/// estimate in the message and the key to change. The limits are the command line's
/// (--max-memory, --max-time) and the Python module's arguments of the same names.

#include "vbi/analysis/run_estimate.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/io/study_parameters.hpp"

namespace vbi {

struct RunLimits {
  double max_memory_bytes = 8.0 * (1u << 30);  ///< refuse runs estimated above this [B]
  double max_seconds = 86400.0;                ///< refuse a crossing estimated longer [s]
};

/// Throws InputError when `scenario` (times `bridge_copies` bridges and `history_copies`
/// histories, for an ensemble's damping levels and threads) is estimated above
/// limits.max_memory_bytes or limits.max_seconds.
void check_run_fits(const RunLimits& limits, const Scenario& scenario, double bridge_copies = 1.0,
                    double history_copies = 1.0);

/// The same for a study: its slowest cell, one bridge per structure, one history per thread
/// (`threads`, 2 when 0: all cores).
void check_study_fits(const RunLimits& limits, const StudyInput& input, int threads);

/// Throws InputError (naming study.replicates, or ensemble.profiles for the shorthand) when the
/// per-sample values the summary holds (analysis/study_table; the spectra are streamed) alone
/// would exceed limits.max_memory_bytes.
void check_study_results_fit(const RunLimits& limits, const Study& study, const StudyInput& input);

/// The study of `config`, as `vbi study` and the Python module build it: read (read_study),
/// checked against `limits` before it is built (check_study_fits, one history a thread of
/// `threads`), built (make_study) and checked again (check_study_results_fit). An InputError or
/// SpecError of its keys carries the config file and line of the key (with_key_locations).
struct CheckedStudy {
  CheckedStudy(const Config& config, const RunLimits& limits, int threads);
  const StudyInput input;
  const Study study;
};

}  // namespace vbi
