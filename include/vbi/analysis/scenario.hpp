#pragma once
/// \file
/// One crossing, fully specified as typed values: bridge, load (a moving force or a vehicle),
/// motion, road, solver, and any further vehicles on the road at the same time (traffic). Assembled
/// by io/ (read_scenario) from the specs the keys set, each declared beside its spec in its own
/// module, or built directly in code (validation, benchmarks, ensembles).

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/recording/sensor_layout.hpp"
#include "vbi/road/road_spec.hpp"
#include "vbi/structure/beam_spec.hpp"
#include "vbi/structure/rayleigh_damping.hpp"
#include "vbi/time/solver_spec.hpp"
#include "vbi/vehicle/moving_force_load.hpp"
#include "vbi/vehicle/vehicle.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

/// What crosses the bridge.
using Load = std::variant<MovingForceLoad, VehicleSpec>;

/// A further vehicle (or force) on the road during the crossing, with its own motion (start,
/// start time, speed, acceleration, direction; vehicle_motion.hpp). Of the same kind as the
/// scenario's own load: all vehicles or all moving forces.
struct TrafficMember {
  Load load = find_vehicle_preset(default_vehicle_preset)->spec;
  VehicleMotion motion;
};

struct Scenario {
  BeamSpec beam;
  RayleighSpec damping;
  Load load = find_vehicle_preset(default_vehicle_preset)->spec;  ///< vehicle 1
  VehicleMotion motion;                                           ///< vehicle 1's, forward
  std::vector<TrafficMember> traffic;  ///< vehicles 2, 3, ... (empty: vehicle 1 alone)
  RoadSpec road;
  SolverSpec solver;
  SensorLayout sensors;  ///< deck sensors beyond the fixed bridge columns (output.sensors)
};

/// The vehicle of `scenario` (vehicle 1), or nullptr for a moving force.
const VehicleSpec* vehicle_of(const Scenario& scenario);

/// How many vehicles (or forces) cross: 1 + scenario.traffic.size().
int n_vehicles(const Scenario& scenario);
/// Vehicle k's load and motion (k = 0: the scenario's own).
const Load& load_of(const Scenario& scenario, int k);
const VehicleMotion& motion_of(const Scenario& scenario, int k);
/// Distance from the front axle to the last [m] (0 for a moving force).
double load_length(const Load& load);
/// The key a vehicle k's motion value is refused as (k = 0: vehicle.*; else the traffic.* list,
/// the value labelled "vehicle N: "; io names a [vehicle.N] section's own key instead).
const char* start_parameter(int k);
const char* speed_parameter(int k);
const char* acceleration_parameter(int k);
/// "" for k = 0, else "vehicle <k+1>: " (to put before the value of a refused traffic entry).
std::string member_label(int k);

/// Every vehicle's spec, vehicle 1 first (empty for moving forces).
std::vector<VehicleSpec> vehicle_specs(const Scenario& scenario);

/// The vehicles of a scenario, assembled, and their traffic.
struct ScenarioTraffic {
  std::vector<std::unique_ptr<Vehicle>> vehicles;  ///< every vehicle, vehicle 1 first
  std::unique_ptr<Traffic> traffic;                ///< over `vehicles`; null for moving forces
};
ScenarioTraffic scenario_traffic(const Scenario& scenario);

/// Distance from the front axle back to each axle [m] ({0} for a moving force).
std::vector<double> axle_distances_behind_front(const Load& load);

}  // namespace vbi
