#pragma once
/// \file
/// What an ensemble's results say, computed from the results alone (io/ only writes it):
/// per group (vehicle, road, nominal speed), signal and damping level against the first level,
/// the band power's quantiles, the AUC, paired fraction and effect size (analysis/detectability),
/// the smallest damping change detectable at AUC >= 0.9; and per group and level the quantiles
/// of the PSD over the roads.

#include <optional>
#include <string>
#include <vector>

#include "vbi/analysis/ensemble.hpp"

namespace vbi {

struct LevelSummary {
  double damping_ratio = 0.0;
  std::size_t n_ok = 0;
  double band_power_median = 0.0, band_power_p05 = 0.0, band_power_p95 = 0.0;  ///< [unit²]
  bool is_reference = false;  ///< the first level: no comparison
  double auc = 0.0;           ///< P(band power falls from the reference to this level) [-]
  double paired_fraction = 0.0;
  double effect_size_log10 = 0.0;
};

struct SignalSummary {
  std::string signal;
  std::vector<LevelSummary> levels;
  std::optional<double> smallest_detectable_change;  ///< Δζ [-] at AUC >= detectable_auc
};

/// PSD quantiles over the roads of one group and level, on the ensemble's frequency grid.
struct PsdQuantiles {
  std::string group;
  double damping_ratio = 0.0;
  std::vector<double> mean, p05, p50, p95;  ///< [unit²/Hz]
};

struct GroupSummary {
  std::string label;  ///< <vehicle>_<road>_v<speed>
  std::vector<SignalSummary> signals;
};

struct EnsembleSummary {
  std::size_t n_planned = 0, n_done = 0, n_ok = 0, n_failed = 0;
  double f1_hz = 0.0;
  FrequencyBand band;
  double detectable_auc = 0.9;
  std::vector<GroupSummary> groups;
  /// Per plan signal: the groups' and levels' PSD quantiles (empty where the signal never applied).
  std::vector<std::vector<PsdQuantiles>> psd;
};

/// The group label of a sample: <vehicle>_<road>_v<nominal speed>.
std::string group_label(const EnsemblePlan& plan, const SampleSpec& sample);

/// Summarises `results` (index order, any subset of the plan: an interrupted run summarises
/// what is done).
EnsembleSummary summarize(const Ensemble& ensemble, const std::vector<SampleResult>& results);

}  // namespace vbi
