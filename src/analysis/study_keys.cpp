// The study keys (study.*: study_keys.hpp), declared beside the values they set.
#include "vbi/analysis/study_keys.hpp"

#include "vbi/analysis/indicator.hpp"

namespace vbi {

namespace {

std::vector<std::string> indicator_names() {
  std::vector<std::string> names;
  for (Indicator i : all_indicators) names.push_back(to_string(i));
  return names;
}

}  // namespace

void declare_study_keys(ParameterList& l, StudyKeys& study) {
  l.add("study.condition", study.condition,
        "the key whose levels the indicators must tell apart, e.g. bridge.damage (default: "
        "bridge.damping_ratio with the levels ensemble.damping_ratios)");
  l.add("study.levels", study.levels,
        "the condition's values separated by |, the first the reference, e.g. none | "
        "6.75:8.25:0.9");
  l.add("study.labels", study.labels,
        "a label per condition level, e.g. healthy,EJ-10% (default: the values)");
  l.add("study.replicates", study.replicates, "",
        "road realisations per cell, seeds road.seed + replicate, shared by the condition's "
        "levels (paired)",
        Range::at_least(1), "ensemble.profiles");
  l.add("study.seed", study.seed, "",
        "study seed: every draw and noise stream is a function of (seed, sample index, name)",
        Range::non_negative(), "ensemble.seed");
  l.add("study.signals", study.signals,
        "signals analysed: history columns, axle_difference, contact<i>_disp, contact<i>_acc "
        "(default: ensemble.signals)");
  l.add("study.indicators", study.indicators, "indicators of every signal", indicator_names());
  l.add("study.band", study.band,
        "band power band low:high [Hz] (default: the reference condition's f1 +- "
        "psd.band_half_width)");
  l.add("study.search_band", study.search_band,
        "peak_frequency search band low:high [Hz] (default: the reference f1 x [0.5, 1.5])");
  l.add("study.sampling_rate", study.sampling_rate, "Hz",
        "the sensors' sampling rate (0 = the solver's 1/solver.dt; else resampled)",
        Range::non_negative());
  l.add("study.anti_alias", study.anti_alias, "Hz",
        "cutoff of the sensors' anti-alias low-pass, order-4 Butterworth, zero phase (0 = none)",
        Range::non_negative());
  l.add("study.crossings", study.crossings, "",
        "numbers of crossings averaged in the power analysis", Range::at_least(1), 1);
  l.add("study.target_auc", study.target_auc, "", "AUC at which a change counts as detected",
        {0.5, 1.0, true, true});
  l.add("study.false_alarm_rate", study.false_alarm_rate, "",
        "false-alarm rate of the detection threshold", {0.0, 1.0, true, true});
  l.add("study.false_detection", study.false_detection, "",
        "error rate of a stated number of crossings (the intervals are at 1 - it): in a study "
        "of no change, the fraction of cells that may state one",
        {0.0, 0.5, true, false});
}

}  // namespace vbi
