#pragma once
/// \file
/// One crossing, fully specified: bridge, load or vehicle, road, solver. Built from the config by
/// io/scenario (read_scenario) or directly in code (validation, benchmarks, ensembles).

#include <string>

#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/road/road_spec.hpp"
#include "vbi/structure/beam_spec.hpp"
#include "vbi/structure/rayleigh_damping.hpp"
#include "vbi/time/integrator_factory.hpp"
#include "vbi/vehicle/vehicle.hpp"

namespace vbi {

struct Scenario {
  BeamSpec beam;
  RayleighSpec damping;
  std::string model = "half_car";  ///< moving_force, quarter_car, half_car, multi_axle
  MovingForce force;               ///< model = moving_force
  VehicleSpec vehicle;             ///< the other models
  VehicleMotion motion;
  RoadSpec road;
  SolverSpec solver;
};

}  // namespace vbi
