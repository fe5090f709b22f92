#include "vbi/analysis/scenario.hpp"

namespace vbi {

const VehicleSpec* vehicle_of(const Scenario& scenario) {
  return std::get_if<VehicleSpec>(&scenario.load);
}

std::vector<double> axle_distances_behind_front(const Load& load) {
  const auto* vehicle = std::get_if<VehicleSpec>(&load);
  if (vehicle == nullptr) return {0.0};
  return axle_distances_behind_front(*vehicle);
}

}  // namespace vbi
