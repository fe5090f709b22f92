#pragma once
/// \file
/// Config (text) -> typed, validated specifications in SI units. Each reader throws InputError
/// naming the key for anything unparsable or out of range.

#include <string>

#include "vbi/analysis/scenario.hpp"
#include "vbi/analysis/signals.hpp"
#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/io/config.hpp"
#include "vbi/structure/beam_spec.hpp"
#include "vbi/structure/rayleigh_damping.hpp"
#include "vbi/time/integrator_factory.hpp"
#include "vbi/vehicle/vehicle.hpp"

namespace vbi {

BeamSpec read_beam_spec(const Config& config);          ///< `bridge.*` geometry, material, damage
RayleighSpec read_rayleigh_spec(const Config& config);  ///< `bridge.damping_*`

SolverSpec read_solver_spec(const Config& config);  ///< `solver.*`

/// `vehicle.model`: moving_force, quarter_car, half_car, multi_axle.
std::string read_vehicle_model(const Config& config);
/// The vehicle of a quarter_car / half_car / multi_axle model from the `vehicle.*` keys.
VehicleSpec read_vehicle_spec(const Config& config);
MovingForce read_moving_force(const Config& config);  ///< moving_force model
VehicleMotion read_vehicle_motion(const Config& config);
RoadSpec read_road_spec(const Config& config);        ///< `road.*`
PsdSettings read_psd_settings(const Config& config);  ///< `psd.*`
/// Everything: the typed, validated scenario of one crossing.
Scenario read_scenario(const Config& config);

}  // namespace vbi
