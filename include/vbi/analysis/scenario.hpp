#pragma once
/// \file
/// One crossing, fully specified as typed values: bridge, load (a moving force or a vehicle),
/// motion, road, solver. Built from the keys by io/ (read_scenario) or directly in code
/// (validation, benchmarks, ensembles). The library never sees a key.

#include <variant>

#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/road/road_spec.hpp"
#include "vbi/structure/beam_spec.hpp"
#include "vbi/structure/rayleigh_damping.hpp"
#include "vbi/time/solver_spec.hpp"
#include "vbi/vehicle/vehicle.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

/// A constant force P crossing at the scenario's motion (Frýba's reference case).
struct MovingForceLoad {
  double force = 1e5;  ///< P [N], downward positive
};

/// What crosses the bridge.
using Load = std::variant<MovingForceLoad, VehicleSpec>;

struct Scenario {
  BeamSpec beam;
  RayleighSpec damping;
  Load load = find_vehicle_preset(default_vehicle_preset)->spec;
  VehicleMotion motion;
  RoadSpec road;
  SolverSpec solver;
  SensorLayout sensors;  ///< deck sensors beyond the fixed bridge columns (output.sensors)
};

/// The vehicle of `scenario`, or nullptr for a moving force.
const VehicleSpec* vehicle_of(const Scenario& scenario);

/// Distance from the front axle back to each axle [m] ({0} for a moving force).
std::vector<double> axle_distances_behind_front(const Load& load);

}  // namespace vbi
