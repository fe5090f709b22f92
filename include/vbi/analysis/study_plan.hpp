#pragma once
/// \file
/// What a study asks: a grid of axes over any declared parameter, one of them the condition
/// (healthy and damaged levels, the first the reference), random draws per sample, replicates
/// (road realisations) per cell, the signals with their sensors, and the indicators.
///
/// The library sees keys only as names: io/ turns each cell's values into the cell's Scenario
/// and a sample's draws into its Scenario (analysis/study.hpp).
///
/// Sample index layout (docs/interface.md, `vbi ensemble`): the replicate is fastest, then the
/// condition level, then the axes, the last axis fastest:
///   index = (group × n_levels + level) × replicates + replicate,
///   group = mixed-radix number of the axes' level indices (axis 0 the most significant).
/// A group is a cell without its condition: every level of a group meets the same replicates
/// (the same road seeds): a paired design.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vbi/analysis/distribution.hpp"
#include "vbi/analysis/indicator.hpp"
#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/signal/sensor_model.hpp"

namespace vbi {

/// A grid axis: a key and its values, as the user wrote them (labels in the outputs).
struct StudyAxis {
  std::string key;
  std::vector<std::string> values;
  /// The key sets only the bridge (its beam and damping: a bridge.* key). Cells that differ
  /// only in such keys, over bridges of one length, drive the same vehicles over the same roads,
  /// and a study drives their approach once a replicate (Study::run). Set by io from the key's
  /// declaration; false shares nothing.
  bool bridge_only = false;
};

/// The condition: the axis the indicators must tell apart. values[0] is the reference.
struct StudyCondition {
  std::string key;
  std::vector<std::string> values;
  std::vector<std::string> labels;  ///< one per value (default: the values)
  /// The change of each level from the reference when the values are numbers (level − reference,
  /// e.g. Δζ); empty when they are not (a damage pattern is labelled, not measured).
  std::vector<double> change;
  /// The key sets only the bridge (StudyAxis::bridge_only).
  bool bridge_only = false;
};

/// A random draw per sample: `key` takes a value from `distribution` (additive: the draw is
/// added to the cell's value, a scatter about the nominal).
struct StudyDraw {
  std::string key;
  Distribution distribution;
  bool additive = false;
  bool integer = false;  ///< the key takes integers: each draw is rounded down (floor)
  /// The key sets only the bridge (StudyAxis::bridge_only): the samples of a replicate still
  /// share their approach when the drawn bridges have one length.
  bool bridge_only = false;
  std::string name() const { return (additive ? "scatter:" : "draw:") + key; }
};

/// White sensor noise: an RMS in the signal's unit, or a one-sided density [unit/√Hz] giving the
/// RMS density √(fs/2) at the sensor's rate fs (signal/sensor_model.hpp, SensorSpec::noise_sigma).
struct NoiseSpec {
  double rms = 0.0;
  double density = 0.0;
};

/// The instruments: one sampling rate (0 = the solver's 1/dt), an optional anti-alias low-pass
/// (order-4 Butterworth, zero phase), and noise per recorded column, found by the column's name
/// (axle1_acc) or else its kind (acc, disp, force, rot, rot_acc, vel, curv, strain, moment: from
/// the column's unit).
struct SensorSettings {
  double sampling_rate_hz = 0.0;
  double anti_alias_hz = 0.0;
  std::map<std::string, NoiseSpec> noise;  ///< by column name or kind
  NoiseSpec noise_for(const std::string& column, const std::string& unit) const;
  /// The instrument on recorded column `column` of unit `unit`: the study's rate and filter with
  /// the column's noise.
  SensorSpec sensor_for(const std::string& column, const std::string& unit) const;
  bool resamples() const { return sampling_rate_hz > 0.0 || anti_alias_hz > 0.0; }
};

/// The kind of a column by its unit: m/s^2 -> acc, m -> disp, N -> force (shear too), rad -> rot,
/// rad/s^2 -> rot_acc, m/s -> vel, 1/m -> curv, 1 -> strain, N m -> moment, anything else -> the
/// unit itself.
std::string signal_kind(const std::string& unit);

/// What the power analysis asks (analysis/power_analysis.hpp).
struct PowerSettings {
  std::vector<std::size_t> crossings{1, 2, 5, 10, 20, 50, 100};
  double target_auc = 0.9;
  double false_detection = 0.05;  ///< α of every statement (power_analysis.hpp)
  double false_alarm_rate = 0.05;
};

/// A sample's place in the plan.
struct SampleCoordinates {
  std::size_t index = 0;
  std::size_t group = 0;                 ///< the cell without its condition
  std::size_t level = 0;                 ///< condition level
  std::size_t cell = 0;                  ///< group × n_levels + level
  std::size_t replicate = 0;             ///< road realisation
  std::vector<std::size_t> axis_levels;  ///< one per axis
};

struct StudyPlan {
  StudyCondition condition;
  std::vector<StudyAxis> axes;
  std::vector<StudyDraw> draws;
  std::size_t replicates = 20;       ///< road realisations per cell: seeds road.seed + replicate
  unsigned long seed = 1;            ///< study seed of every draw and of the noise
  std::vector<std::string> signals;  ///< catalogue names
  std::vector<Indicator> indicators{Indicator::band_power, Indicator::rms};
  std::optional<FrequencyBand> band;         ///< fixed band power band (else reference f1 ± hw)
  std::optional<FrequencyBand> search_band;  ///< peak search (else reference f1 × [0.5, 1.5])
  SensorSettings sensors;
  PowerSettings power;
  bool keep_histories = false;

  std::size_t n_levels() const { return condition.values.size(); }
  std::size_t n_groups() const;
  std::size_t n_cells() const { return n_groups() * n_levels(); }
  std::size_t n_samples() const { return n_cells() * replicates; }
  SampleCoordinates sample(std::size_t index) const;
  /// The axis levels of a group (mixed radix, axis 0 most significant).
  std::vector<std::size_t> axis_levels(std::size_t group) const;
  /// The group's label: `key=value` of every axis joined by ' ' ("all" without axes).
  std::string group_label(std::size_t group) const;
  /// Indicator columns: signal-major, indicators fastest.
  std::size_t n_indicator_columns() const { return signals.size() * indicators.size(); }
};

}  // namespace vbi
