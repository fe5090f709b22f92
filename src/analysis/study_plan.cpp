#include "vbi/analysis/study_plan.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

std::string signal_kind(const std::string& unit) {
  if (unit == "m/s^2") return "acc";
  if (unit == "m") return "disp";
  if (unit == "N") return "force";
  if (unit == "rad") return "rot";
  if (unit == "rad/s^2") return "rot_acc";
  if (unit == "m/s") return "vel";
  if (unit == "1/m") return "curv";
  if (unit == "1") return "strain";
  if (unit == "N m") return "moment";
  return unit;
}

NoiseSpec SensorSettings::noise_for(const std::string& column, const std::string& unit) const {
  if (const auto it = noise.find(column); it != noise.end()) return it->second;
  if (const auto it = noise.find(signal_kind(unit)); it != noise.end()) return it->second;
  return {};
}

SensorSpec SensorSettings::sensor_for(const std::string& column, const std::string& unit) const {
  const NoiseSpec n = noise_for(column, unit);
  SensorSpec spec;
  spec.noise_rms = n.rms;
  spec.noise_density = n.density;
  spec.sampling_rate_hz = sampling_rate_hz;
  spec.anti_alias_hz = anti_alias_hz;
  return spec;
}

std::size_t StudyPlan::n_groups() const {
  std::size_t n = 1;
  for (const StudyAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> StudyPlan::axis_levels(std::size_t group) const {
  std::vector<std::size_t> levels(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    levels[k] = group % axes[k].values.size();
    group /= axes[k].values.size();
  }
  return levels;
}

SampleCoordinates StudyPlan::sample(std::size_t index) const {
  if (index >= n_samples())
    throw PreconditionError("StudyPlan::sample", std::to_string(index),
                            "must be below the number of samples " + std::to_string(n_samples()));
  SampleCoordinates s;
  s.index = index;
  s.replicate = index % replicates;
  s.cell = index / replicates;
  s.level = s.cell % n_levels();
  s.group = s.cell / n_levels();
  s.axis_levels = axis_levels(s.group);
  return s;
}

std::string StudyPlan::group_label(std::size_t group) const {
  if (axes.empty()) return "all";
  const std::vector<std::size_t> levels = axis_levels(group);
  std::string label;
  for (std::size_t k = 0; k < axes.size(); ++k)
    label += (k ? " " : "") + axes[k].key + "=" + axes[k].values[levels[k]];
  return label;
}

}  // namespace vbi
