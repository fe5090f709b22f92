#pragma once
/// \file
/// What `vbi ensemble` writes in its --out folder:
///   plan.json      the resolved keys of the plan (so --resume can refuse another plan's folder)
///   journal.jsonl  one line per finished sample, appended after every chunk (kept until the end)
///   samples.csv    one row per sample: index, vehicle, road_class, damping_ratio, speed, seed,
///                  status, <signal>_band_power ..., <signal>_rms ..., message
///   psd_<signal>.csv  frequency_hz, then per group (vehicle, class, speed) and damping level:
///                  mean, p05, p50, p95 of the PSD over the roads
///   summary.json   per group, signal and level against the lowest level: AUC, paired fraction,
///                  effect size; the smallest damping change detectable at AUC >= 0.9.

#include <string>
#include <vector>

#include "vbi/analysis/ensemble.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/journal.hpp"

namespace vbi {

/// The canonical plan text (JSON) of `config`.
std::string ensemble_plan_json(const Config& config);

/// Writes samples.csv, psd_<signal>.csv and summary.json from `results` (index order, any subset
/// of the plan: an interrupted run writes what is done); the statistics are analysis/'s
/// summarize(). Returns the summary text.
std::string write_ensemble_outputs(const std::string& folder, const Ensemble& ensemble,
                                   const std::vector<SampleResult>& results, double wall_time_s);

}  // namespace vbi
