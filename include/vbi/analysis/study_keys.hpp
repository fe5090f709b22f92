#pragma once
/// \file
/// The study keys (study.*: docs/interface.md, docs/guide/studies.md), declared beside the values
/// they set. io turns them, with the open sections study.axis.<key>, study.draw.<key>, ... and the
/// ensemble.* shorthand, into a StudyPlan (io/study_parameters.hpp): a condition or axis names
/// other keys, which only the whole configuration knows.

#include <optional>
#include <string>
#include <vector>

#include "vbi/core/parameter_list.hpp"

namespace vbi {

struct StudyKeys {
  std::string condition;  ///< a key; empty = bridge.damping_ratio (ensemble.*)
  std::string levels;     ///< `|`-separated values of the condition key
  std::vector<std::string> labels;
  std::optional<double> replicates, seed;  ///< unset = ensemble.profiles, ensemble.seed
  std::vector<std::string> signals;        ///< empty = ensemble.signals
  std::vector<std::string> indicators{"band_power", "rms"};
  std::string band, search_band;  ///< low:high [Hz]; empty = from the reference f1
  double sampling_rate = 0.0;     ///< [Hz]; 0 = the solver's rate
  double anti_alias = 0.0;        ///< [Hz]; 0 = no filter
  std::vector<double> crossings{1, 2, 5, 10, 20, 50, 100};
  double target_auc = 0.9;
  double false_alarm_rate = 0.05;
  double false_detection = 0.05;
};

/// Binds the study.* keys to `study`.
void declare_study_keys(ParameterList& list, StudyKeys& study);

}  // namespace vbi
