// The ensemble.* shorthand translated into the study.* plan (ensemble_shorthand.hpp).
#include "ensemble_shorthand.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"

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

std::optional<ShorthandLevels> shorthand_condition(const RunParameters& p) {
  if (!p.study_condition.empty()) return std::nullopt;
  const std::vector<double>& z = p.ensemble_damping_ratios;
  for (std::size_t i = 1; i < z.size(); ++i)
    if (!(z[i] > z[i - 1]))
      throw InputError("ensemble.damping_ratios", join_numbers(z, ","),
                       "must increase strictly (the first is the reference level)");
  return numbers_as_levels("ensemble.damping_ratios", "bridge.damping_ratio", z);
}

std::vector<ShorthandLevels> shorthand_axes(const RunParameters& p,
                                            const std::set<std::string>& user_axes) {
  const bool shorthand = p.study_condition.empty();
  const auto by_default = [&](const std::string& k) { return shorthand && !user_axes.count(k); };
  std::vector<ShorthandLevels> axes;
  if (!p.ensemble_vehicles.empty() || by_default("vehicle.model"))
    axes.push_back(words_as_levels("ensemble.vehicles", "vehicle.model",
                                   p.ensemble_vehicles.empty()
                                       ? std::vector<std::string>{p.vehicle_model}
                                       : p.ensemble_vehicles));
  if (!p.ensemble_road_classes.empty()) {
    if (p.road_profile != "iso8608")
      throw InputError("ensemble.road_classes", p.ensemble_road_classes.front(),
                       "needs road.profile = iso8608");
    if (p.road_psd_level && p.ensemble_road_classes.size() > 1)
      throw InputError("ensemble.road_classes", p.ensemble_road_classes.front() + ",...",
                       "road.psd_level fixes one level; give either it or several classes");
  }
  if (!p.ensemble_road_classes.empty() ||
      (by_default("road.class") && p.road_profile == "iso8608"))
    axes.push_back(words_as_levels("ensemble.road_classes", "road.class",
                                   p.ensemble_road_classes.empty()
                                       ? std::vector<std::string>{p.road_class}
                                       : p.ensemble_road_classes));
  if (!p.ensemble_speeds.empty() || by_default("vehicle.speed"))
    axes.push_back(numbers_as_levels(
        "ensemble.speeds", "vehicle.speed",
        p.ensemble_speeds.empty() ? std::vector<double>{p.motion.speed} : p.ensemble_speeds));
  return axes;
}

Spelled<unsigned long> replicates_of(const RunParameters& p) {
  if (p.study_replicates) return {integer("study.replicates", *p.study_replicates), "study.replicates"};
  return {p.ensemble_profiles, "ensemble.profiles"};
}

Spelled<unsigned long> seed_of(const RunParameters& p) {
  if (p.study_seed) return {integer("study.seed", *p.study_seed), "study.seed"};
  return {p.ensemble_seed, "ensemble.seed"};
}

Spelled<std::vector<std::string>> signals_of(const RunParameters& p) {
  if (!p.study_signals.empty()) return {p.study_signals, "study.signals"};
  return {p.ensemble_signals, "ensemble.signals"};
}

Spelled<double> acceleration_noise_of(const RunParameters& p) {
  return {p.ensemble_noise, "ensemble.noise"};
}

std::optional<Spelled<Distribution>> speed_scatter_of(const RunParameters& p) {
  if (!(p.ensemble_speed_scatter > 0)) return std::nullopt;
  return Spelled<Distribution>{
      Distribution{Distribution::Kind::normal, 0.0, p.ensemble_speed_scatter},
      "ensemble.speed_scatter"};
}

}  // namespace vbi
