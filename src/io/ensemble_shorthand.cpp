// The ensemble.* keys (ensemble_keys.hpp) and their translation into the study.* plan
// (ensemble_shorthand.hpp).
#include "ensemble_shorthand.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/io/ensemble_keys.hpp"
#include "vbi/road/road_keys.hpp"
#include "vbi/vehicle/vehicle_keys.hpp"

namespace vbi {

namespace {

ShorthandLevels numbers_as_levels(const std::string& written_as, const std::string& key,
                                  const std::vector<double>& numbers) {
  ShorthandLevels levels{written_as, key, {}, {}};
  for (double x : numbers) {
    levels.values.push_back(format_number(x));  // the label; the cell takes `exact`
    levels.exact.push_back(x);
  }
  return levels;
}

ShorthandLevels words_as_levels(const std::string& written_as, const std::string& key,
                                const std::vector<std::string>& words) {
  return {written_as, key, words, std::vector<std::optional<double>>(words.size())};
}

/// `x` of the number key `k` as an unsigned integer (its declaration gave the range).
unsigned long integer(const char* k, double x) {
  if (x != std::floor(x) || x > 9e15) throw InputError(k, format_number(x), "must be an integer");
  return static_cast<unsigned long>(x);
}

}  // namespace

std::optional<ShorthandLevels> shorthand_condition(const RunSpec& p) {
  if (!p.study.condition.empty()) return std::nullopt;
  const std::vector<double>& z = p.ensemble.damping_ratios;
  for (std::size_t i = 1; i < z.size(); ++i)
    if (!(z[i] > z[i - 1]))
      throw InputError("ensemble.damping_ratios", join_numbers(z, ","),
                       "must increase strictly (the first is the reference level)");
  return numbers_as_levels("ensemble.damping_ratios", "bridge.damping_ratio", z);
}

std::vector<ShorthandLevels> shorthand_axes(const RunSpec& p,
                                            const std::set<std::string>& user_axes) {
  const bool shorthand = p.study.condition.empty();
  const auto by_default = [&](const std::string& k) { return shorthand && !user_axes.count(k); };
  std::vector<ShorthandLevels> axes;
  if (!p.ensemble.vehicles.empty() || by_default("vehicle.model"))
    axes.push_back(words_as_levels("ensemble.vehicles", "vehicle.model",
                                   p.ensemble.vehicles.empty()
                                       ? std::vector<std::string>{p.vehicle.model}
                                       : p.ensemble.vehicles));
  if (!p.ensemble.road_classes.empty()) {
    if (p.road.profile != "iso8608")
      throw InputError("ensemble.road_classes", p.ensemble.road_classes.front(),
                       "needs road.profile = iso8608");
    if (p.road.psd_level && p.ensemble.road_classes.size() > 1)
      throw InputError("ensemble.road_classes", p.ensemble.road_classes.front() + ",...",
                       "road.psd_level fixes one level; give either it or several classes");
  }
  if (!p.ensemble.road_classes.empty() || (by_default("road.class") && p.road.profile == "iso8608"))
    axes.push_back(words_as_levels("ensemble.road_classes", "road.class",
                                   p.ensemble.road_classes.empty()
                                       ? std::vector<std::string>{p.road.road_class}
                                       : p.ensemble.road_classes));
  if (!p.ensemble.speeds.empty() || by_default("vehicle.speed"))
    axes.push_back(numbers_as_levels("ensemble.speeds", "vehicle.speed",
                                     p.ensemble.speeds.empty()
                                         ? std::vector<double>{p.vehicle.motion.speed}
                                         : p.ensemble.speeds));
  return axes;
}

Spelled<unsigned long> replicates_of(const RunSpec& p) {
  if (p.study.replicates)
    return {integer("study.replicates", *p.study.replicates), "study.replicates"};
  return {p.ensemble.profiles, "ensemble.profiles"};
}

Spelled<unsigned long> seed_of(const RunSpec& p) {
  if (p.study.seed) return {integer("study.seed", *p.study.seed), "study.seed"};
  return {p.ensemble.seed, "ensemble.seed"};
}

Spelled<std::vector<std::string>> signals_of(const RunSpec& p) {
  if (!p.study.signals.empty()) return {p.study.signals, "study.signals"};
  return {p.ensemble.signals, "ensemble.signals"};
}

Spelled<double> acceleration_noise_of(const RunSpec& p) {
  return {p.ensemble.noise, "ensemble.noise"};
}

std::optional<Spelled<Distribution>> speed_scatter_of(const RunSpec& p) {
  if (!(p.ensemble.speed_scatter > 0)) return std::nullopt;
  return Spelled<Distribution>{
      Distribution{Distribution::Kind::normal, 0.0, p.ensemble.speed_scatter},
      "ensemble.speed_scatter"};
}

void declare_ensemble_keys(ParameterList& l, EnsembleKeys& ensemble) {
  l.add("ensemble.damping_ratios", ensemble.damping_ratios, "",
        "bridge damping levels, ascending; the first is the reference", {0.0, 1.0, false, true}, 2);
  l.add("ensemble.profiles", ensemble.profiles, "",
        "road realisations per damping level (seeds road.seed + i)", Range::at_least(1));
  l.add("ensemble.speeds", ensemble.speeds, "m/s", "nominal speeds (default: vehicle.speed)",
        Range::positive());
  l.add("ensemble.vehicles", ensemble.vehicles,
        "vehicle presets, e.g. quarter_car,half_car (default: vehicle.model)",
        vehicle_preset_names());
  l.add("ensemble.road_classes", ensemble.road_classes,
        "ISO 8608 classes, e.g. A,B (default: road.class; needs road.profile = iso8608)",
        road_class_names());
  l.add("ensemble.signals", ensemble.signals,
        "signals analysed (default: axle1_acc, and axle_difference for vehicles with two or more "
        "axles)");
  l.add("ensemble.noise", ensemble.noise, "signal unit",
        "RMS of white sensor noise added to each measured signal (m/s^2 for accelerations)",
        Range::non_negative());
  l.add("ensemble.speed_scatter", ensemble.speed_scatter, "m/s",
        "RMS scatter of the speed about its nominal value, drawn per sample",
        Range::non_negative());
  l.add("ensemble.seed", ensemble.seed, "",
        "base seed of the noise and speed draws (per sample from (seed, index))",
        Range::non_negative());
  l.add("ensemble.keep_histories", ensemble.keep_histories,
        "true: also keep every sample's sensor history (histories/, ensemble.history_format)");
  l.add_choice("ensemble.history_format", ensemble.history_format,
               "the kept histories: hdf5 (histories/<writer>.<session>.<chunk>.h5, a dataset "
               "sample_<index> each) or csv (histories/sample_<index>.csv)",
               {"hdf5", "csv"});
  l.add("ensemble.history_compression", ensemble.history_compression, "",
        "deflate level of the kept HDF5 histories (after the shuffle filter; 0: none); the "
        "chunks are compressed on the study's threads",
        Range{0.0, 9.0});
  l.add("ensemble.spectra_compression", ensemble.spectra_compression, "",
        "deflate level of the spectra store spectra/*.h5 (after the shuffle filter; 0: none, "
        "the default: the spectra keep ~80 % of their size at 4 for 3x the time of the write, "
        "which runs between the study's chunks)",
        Range{0.0, 9.0});
}

}  // namespace vbi
