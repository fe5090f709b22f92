#include "vbi/analysis/scenario.hpp"

namespace vbi {

const VehicleSpec* vehicle_of(const Scenario& scenario) {
  return std::get_if<VehicleSpec>(&scenario.load);
}

std::vector<double> axle_distances_behind_front(const Load& load) {
  const auto* vehicle = std::get_if<VehicleSpec>(&load);
  if (vehicle == nullptr) return {0.0};
  std::vector<double> d;
  for (const Axle& a : vehicle->axles) d.push_back(vehicle->axles.front().offset - a.offset);
  return d;
}

}  // namespace vbi
