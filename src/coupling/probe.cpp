#include "vbi/coupling/probe.hpp"

namespace vbi {

std::vector<Probe> bridge_probes(const BeamStructure& beam) {
  const double first_span = beam.spec().span_lengths.front();  // [m]
  const BeamLocation midspan = beam.locate(0.5 * first_span);
  // A quarter-span sensor sees the even modes too (mode 2 has its node at midspan).
  const BeamLocation quarter = beam.locate(0.25 * first_span);
  const SignalWindow crossing{};
  return {
      {"t", "s", crossing, ProbeQuantity::time, -1, -1, {}},
      {"x_front", "m", crossing, ProbeQuantity::front_position, -1, -1, {}},
      {"bridge_mid_disp", "m", crossing, ProbeQuantity::bridge_displacement, -1, -1, midspan},
      {"bridge_mid_acc", "m/s^2", crossing, ProbeQuantity::bridge_acceleration, -1, -1, midspan},
      {"bridge_quarter_disp", "m", crossing, ProbeQuantity::bridge_displacement, -1, -1, quarter},
      {"bridge_quarter_acc", "m/s^2", crossing, ProbeQuantity::bridge_acceleration, -1, -1,
       quarter},
  };
}

std::vector<std::string> probe_names(const std::vector<Probe>& probes) {
  std::vector<std::string> names;
  names.reserve(probes.size());
  for (const Probe& p : probes) names.push_back(p.name);
  return names;
}

}  // namespace vbi
