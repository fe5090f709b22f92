#pragma once
// The ensemble.* keys, the seed study's spelling from before the general study.* plan: what each
// stands for in that plan, in this one place (the legacy translator). The study reader
// (study_parameters.cpp) reads only the plan; where a value came from the shorthand, the key
// the user wrote (written_as) is the one an error names.

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "vbi/analysis/study_plan.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi {

/// The levels of a condition or an axis the shorthand gives: `key` takes `values` (as text, the
/// labels), each made from the number `exact` where it was one.
struct ShorthandLevels {
  std::string written_as;  ///< the ensemble.* key (or the key itself, for a one-level axis)
  std::string key;
  std::vector<std::string> values;
  std::vector<std::optional<double>> exact;  ///< one per value
};

/// A value of the plan with the key it was given as.
template <class T>
struct Spelled {
  T value;
  std::string written_as;
};

/// Without study.condition: the condition bridge.damping_ratio at the levels
/// ensemble.damping_ratios (which must increase); with it, nothing.
std::optional<ShorthandLevels> shorthand_condition(const RunSpec& p);

/// The axes of ensemble.vehicles, ensemble.road_classes, ensemble.speeds, in the seed study's
/// order (vehicle, road class, speed). Without study.condition they are always there, one level
/// each (vehicle.model, road.class on an ISO road, vehicle.speed) so that every group is labelled
/// by them, unless a study.axis entry over the key (`user_axes`) replaces one.
std::vector<ShorthandLevels> shorthand_axes(const RunSpec& p,
                                            const std::set<std::string>& user_axes);

/// study.replicates, else ensemble.profiles (each replicate a road realisation). Throws
/// InputError for a study.replicates that is not an integer.
Spelled<unsigned long> replicates_of(const RunSpec& p);
/// study.seed, else ensemble.seed. Throws InputError for a study.seed that is not an integer.
Spelled<unsigned long> seed_of(const RunSpec& p);
/// study.signals, else ensemble.signals (empty: the default signals, named as ensemble.signals).
Spelled<std::vector<std::string>> signals_of(const RunSpec& p);
/// ensemble.noise: the RMS of white noise on every acceleration, study.noise.acc (0: none).
Spelled<double> acceleration_noise_of(const RunSpec& p);
/// ensemble.speed_scatter: study.scatter.vehicle.speed = normal(0, it); nothing at 0.
std::optional<Spelled<Distribution>> speed_scatter_of(const RunSpec& p);

}  // namespace vbi
