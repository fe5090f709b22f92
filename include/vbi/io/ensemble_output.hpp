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

namespace vbi {

/// The canonical plan text (JSON) of `config`.
std::string ensemble_plan_json(const Config& config);

/// What a journal record of this plan must hold.
struct JournalShape {
  std::size_t n_samples = 0;  ///< indices are below this
  std::size_t n_signals = 0;  ///< band_power, rms, psd have this many entries
  std::size_t n_bins = 0;     ///< a psd entry is empty or has this many values
};

/// For --resume: throws InputError("--resume", folder, ...) if the folder has no plan.json, an
/// unreadable one, or one of another plan; returns the finished samples of its journal. Invalid
/// lines and repeated indices are skipped (those samples run again); a last line cut by a kill is
/// cut back in the file.
std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       const JournalShape& shape);

/// Appends finished samples to the journal, fsynced. Non-finite numbers are stored as "nan",
/// "inf", "-inf" so that they read back.
void append_journal(const std::string& folder, const std::vector<SampleResult>& results);

/// Writes samples.csv, psd_<signal>.csv and summary.json from `results` (index order, any subset
/// of the plan: an interrupted run writes what is done); the statistics are analysis/'s
/// summarize(). Returns the summary text.
std::string write_ensemble_outputs(const std::string& folder, const Ensemble& ensemble,
                                   const std::vector<SampleResult>& results, double wall_time_s);

}  // namespace vbi
