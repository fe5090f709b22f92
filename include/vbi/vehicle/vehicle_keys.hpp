#pragma once
/// \file
/// The vehicle keys, declared beside the values they set: vehicle 1's model, file, motion and
/// changes to its preset (vehicle.*), and a further vehicle's (vehicle.<n>.*, section
/// [vehicle.<n>]). docs/interface.md lists them; io turns them into VehicleSpecs and traffic.

#include <optional>
#include <string>
#include <vector>

#include "vbi/core/parameter_list.hpp"
#include "vbi/vehicle/moving_force_load.hpp"
#include "vbi/vehicle/vehicle_motion.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

/// Changes to a vehicle preset's values (vehicle.* for vehicle 1, vehicle.N.* for vehicle N);
/// unset or empty = the preset's.
struct VehicleChanges {
  std::optional<double> body_mass;           ///< [kg]
  std::optional<double> body_pitch_inertia;  ///< [kg m^2]
  std::optional<double> axle_spacing;        ///< [m]
  std::optional<double> gravity;             ///< [m/s^2]
  std::vector<double> axle_offsets;          ///< [m], front first
  /// One value or one per axle: [kg], [N/m], [N s/m], [N/m], [N s/m].
  std::vector<double> axle_mass, suspension_stiffness, suspension_damping, tyre_stiffness,
      tyre_damping;
  /// Whether any value other than gravity is given (a multibody vehicle takes gravity only).
  bool changes_rigid_preset() const;
};

/// Vehicle 1 (section [vehicle], keys vehicle.*).
struct VehicleKeys {
  std::string model = default_vehicle_preset;  ///< moving_force, a vehicle preset or file
  std::string file;                            ///< model = file: a multibody vehicle file
  MovingForceLoad force;                       ///< model = moving_force: its force
  VehicleMotion motion;                        ///< speed, start, acceleration, speed profile
  VehicleChanges changes;                      ///< of its preset
};

/// A further vehicle N >= 2 (section [vehicle.N], keys vehicle.N.*; or one entry of the
/// traffic.* lists, their shorthand). Unset = as vehicle 1, or the default named.
struct FurtherVehicleKeys {
  std::string model;       ///< empty = vehicle.model
  std::string file;        ///< model = file: empty = vehicle.file
  VehicleChanges changes;  ///< of its preset; where its model is vehicle 1's, vehicle 1's apply
  std::optional<double> force;         ///< [N]; unset = vehicle.force
  std::optional<double> speed;         ///< [m/s]; unset = vehicle 1's at t = 0
  std::optional<double> start;         ///< [m]; unset = its place in a convoy (traffic.headway)
  std::optional<double> start_time;    ///< [s]; unset = 0
  std::optional<double> acceleration;  ///< [m/s^2]; unset = 0
  std::string direction;               ///< forward | backward; empty = forward
};

/// The choices of vehicle.model: moving_force, every preset, file.
std::vector<std::string> vehicle_model_names();
/// The names of the vehicle presets.
std::vector<std::string> vehicle_preset_names();

/// Binds vehicle 1's keys (vehicle.*) to `vehicle`.
void declare_vehicle_keys(ParameterList& list, VehicleKeys& vehicle);
/// The changes to a preset, as `prefix` + body_mass, ... (`of_vehicle` starts each help text:
/// "" for vehicle 1, "vehicle N: " for a further one).
void declare_vehicle_changes(ParameterList& list, VehicleChanges& changes,
                             const std::string& prefix, const std::string& of_vehicle);
/// The keys vehicle.<number>.* of a further vehicle.
void declare_further_vehicle_keys(ParameterList& list, FurtherVehicleKeys& vehicle,
                                  const std::string& number);

}  // namespace vbi
