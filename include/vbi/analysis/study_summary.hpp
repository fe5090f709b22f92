#pragma once
/// \file
/// What a study's results say, computed from the results alone (io/ only writes it): per group,
/// signal and indicator, each condition level's quantiles and, against the reference level, the
/// paired power analysis (analysis/power_analysis.hpp: the rank AUC of one crossing with its
/// interval, the standardised change, AUC of the mean over n crossings, the crossings needed as a
/// statement at error rate study.false_detection, or why none is made) and the paired fraction;
/// per group, level and signal the PSD's quantiles over the replicates.

#include <optional>
#include <string>
#include <vector>

#include "vbi/analysis/power_analysis.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/analysis/study_table.hpp"
#include "vbi/core/progress.hpp"

namespace vbi {

struct LevelSummary {
  std::size_t level = 0;
  std::string label;
  std::optional<double> change;  ///< level − reference, for a numeric condition
  std::size_t n_ok = 0;
  double median = 0.0, p05 = 0.0, p95 = 0.0;  ///< of the indicator [indicator unit]
  bool is_reference = false;                  ///< the first level: no comparison
  PowerAnalysis power;                        ///< against the reference (not for it)
  /// Fraction of replicates whose value rose from the reference road to this level's on the
  /// same road (the paired comparison) [-].
  double paired_fraction_increase = 0.0;
};

struct IndicatorSummary {
  std::size_t signal = 0;  ///< plan signal
  Indicator indicator = Indicator::band_power;
  std::string name;  ///< `<signal>_<indicator>`
  std::string unit;
  std::vector<LevelSummary> levels;
  /// The first level (in plan order) for which a number of crossings is stated.
  std::optional<std::size_t> first_detected_level;
};

struct GroupSummary {
  std::size_t group = 0;
  std::string label;
  double reference_f1_hz = 0.0;
  FrequencyBand band, search_band;
  std::vector<IndicatorSummary> indicators;
};

/// PSD quantiles over the replicates of one group, level and signal, on the study's grid.
struct PsdQuantiles {
  std::size_t group = 0, level = 0, signal = 0;
  std::vector<double> mean, p05, p50, p95;  ///< [unit²/Hz]
};

struct StudySummary {
  std::size_t n_planned = 0, n_done = 0, n_ok = 0, n_failed = 0;
  std::vector<GroupSummary> groups;
  std::vector<PsdQuantiles> psd;
};

/// The options of a study's power analyses: its settings, paired (value r of every level is
/// replicate r, on the same road). One place for the summary and the answer's texts.
PowerAnalysisOptions power_options(const PowerSettings& settings);

/// Summarises `results` (index order, any subset of the plan: an interrupted run summarises
/// what is done). The power analyses run in parallel on `n_threads` (0 = OpenMP default); the
/// numbers do not depend on it.
StudySummary summarize(const Study& study, const std::vector<SampleResult>& results,
                       int n_threads = 0);

/// The PSD quantiles of a cell are taken over its first this many ok replicates (in index order;
/// all of them when it has no more), the mean over all of them: a fixed, deterministic reservoir,
/// so that a study of 10^6 samples summarises its spectra in O(reservoir × bins) memory and any
/// split of the samples gives the same numbers. (The replicates are independent roads, so the
/// first ones are a random sample of them.)
constexpr std::size_t psd_quantile_reservoir = 2048;

/// The same from the compact table: the indicator values from `table`, each ok sample's spectra
/// through `fetch`, called in index order, one cell and signal at a time. `progress`: "spectra
/// quantiles", the cells done.
StudySummary summarize(const Study& study, const StudyTable& table, const SpectrumFetch& fetch,
                       int n_threads = 0, const ProgressCallback& progress = {});

}  // namespace vbi
