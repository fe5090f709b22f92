#pragma once
/// \file
/// What `vbi ensemble` writes in its --out folder (docs/interface.md, "Study outputs"):
///   plan.json           the resolved keys of the plan (so --resume can refuse another plan's
///                       folder)
///   journal.jsonl       one line per finished sample, appended after every chunk
///   samples.csv         one row per sample: its coordinates (group, condition, replicate, one
///                       column per axis and per draw, vehicle, road class and seed, nominal and
///                       driven speed), one column per indicator, status, message
///   samples.units.json  unit, type and meaning of every samples.csv column
///   spectra.csv         long form: group, condition, signal, frequency_hz, mean, p05, p50, p95
///                       of the PSD over the replicates
///   power.csv           long form: group, signal, indicator, condition, n_crossings, AUC of the
///                       mean over n crossings with its CI, detection rate at the false-alarm rate
///   summary.json        per group, indicator and level: quantiles, AUC (directional and
///                       two-sided, with CI), paired fraction, crossings needed; numbers as numbers

#include <string>
#include <vector>

#include "vbi/analysis/study.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/journal.hpp"
#include "vbi/io/study_parameters.hpp"

namespace vbi {

/// The canonical plan text (JSON) of `config`.
std::string ensemble_plan_json(const Config& config);

/// Writes samples.csv, samples.units.json, spectra.csv, power.csv and summary.json from
/// `results` (index order, any subset of the plan: an interrupted run writes what is done); the
/// statistics are analysis/'s summarize(). Returns the summary text.
std::string write_ensemble_outputs(const std::string& folder, const Study& study,
                                   const StudyInput& input,
                                   const std::vector<SampleResult>& results, double wall_time_s,
                                   int n_threads = 0);

}  // namespace vbi
