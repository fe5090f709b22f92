#include "vbi/analysis/scenario.hpp"

namespace vbi {

const VehicleSpec* vehicle_of(const Scenario& scenario) {
  return std::get_if<VehicleSpec>(&scenario.load);
}

std::vector<VehicleSpec> vehicle_specs(const Scenario& scenario) {
  std::vector<VehicleSpec> specs;
  for (int k = 0; k < n_vehicles(scenario); ++k)
    if (const auto* v = std::get_if<VehicleSpec>(&load_of(scenario, k))) specs.push_back(*v);
  return specs;
}

ScenarioTraffic scenario_traffic(const Scenario& scenario) {
  ScenarioTraffic out;
  if (vehicle_of(scenario) == nullptr) return out;
  std::vector<Traffic::Member> members;
  for (int k = 0; k < n_vehicles(scenario); ++k) {
    out.vehicles.push_back(std::make_unique<Vehicle>(std::get<VehicleSpec>(load_of(scenario, k))));
    members.push_back({out.vehicles.back().get(), motion_of(scenario, k)});
  }
  out.traffic = std::make_unique<Traffic>(std::move(members));
  return out;
}

int n_vehicles(const Scenario& scenario) {
  return 1 + static_cast<int>(scenario.traffic.size());
}

const Load& load_of(const Scenario& scenario, int k) {
  return k == 0 ? scenario.load : scenario.traffic[k - 1].load;
}

const VehicleMotion& motion_of(const Scenario& scenario, int k) {
  return k == 0 ? scenario.motion : scenario.traffic[k - 1].motion;
}

double load_length(const Load& load) { return axle_distances_behind_front(load).back(); }

const char* start_parameter(int k) {
  return k == 0 ? "vehicle.start" : "traffic.starts";
}
const char* speed_parameter(int k) {
  return k == 0 ? "vehicle.speed" : "traffic.speeds";
}
const char* acceleration_parameter(int k) {
  return k == 0 ? "vehicle.acceleration" : "traffic.accelerations";
}

std::string member_label(int k) {
  return k == 0 ? std::string() : "vehicle " + std::to_string(k + 1) + ": ";
}

std::vector<double> axle_distances_behind_front(const Load& load) {
  const auto* vehicle = std::get_if<VehicleSpec>(&load);
  if (vehicle == nullptr) return {0.0};
  return axle_distances_behind_front(*vehicle);
}

}  // namespace vbi
