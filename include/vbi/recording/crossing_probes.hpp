#pragma once
/// \file
/// The history columns of a crossing, in order: bridge_probes() (t, x_front, the bridge's fixed
/// sensors), then each vehicle's columns (or each further force's x_front), then the deck
/// sensors of the layout (sensor_probes()), restricted to layout.recorded. The same list names
/// the columns of history.csv, the signals of a study and the values a recorder writes.

#include <string>
#include <vector>

#include "vbi/recording/probe.hpp"
#include "vbi/recording/sensor_layout.hpp"
#include "vbi/structure/beam_structure.hpp"
#include "vbi/vehicle/vehicle.hpp"

namespace vbi {

/// Appends the history columns of one vehicle whose DOFs start at `first_dof` of the stacked
/// vehicle DOFs and whose front wheel is global wheel `first_wheel`, each column name prefixed
/// with `prefix` (vehicle 1: "", vehicle k >= 2: "v<k>_"): for each coordinate
/// (Vehicle::coordinates(): `body` or `body<k>`, `..._pitch`, `axle<i>`, axles from 1 = the
/// vehicle's front) `_disp` and `_acc` (a pitch: `_acc` only), or with `all_dofs` `_disp`, `_vel`,
/// `_acc` of every one; then `contact<i>_force` ... and `road<i>` ... (windows and probe axles by
/// global wheel index). Adding a vehicle column is one line here
/// (src/recording/crossing_probes.cpp).
void append_vehicle_probes(std::vector<Probe>& probes, const Vehicle& vehicle, bool all_dofs,
                           const std::string& prefix, Index first_dof, int first_wheel);

/// The columns of `vehicles` (vehicle 1 first) crossing `beam`: bridge_probes(), then vehicle 1's
/// append_vehicle_probes(), then for each further vehicle k `v<k>_x_front` and its own columns
/// prefixed `v<k>_`, then the sensor_probes() of `sensors` (under-wheel columns by global wheel
/// index). Throws PreconditionError for a recorded name that is not among them.
std::vector<Probe> vehicle_crossing_probes(const BeamStructure& beam,
                                           const std::vector<const Vehicle*>& vehicles,
                                           const SensorLayout& sensors = SensorLayout{});
/// The same from the vehicles' specs, without a crossing (a study's signal catalogues).
std::vector<Probe> vehicle_crossing_probes(const BeamStructure& beam,
                                           const std::vector<VehicleSpec>& vehicles,
                                           const SensorLayout& sensors = SensorLayout{});
std::vector<Probe> vehicle_crossing_probes(const BeamStructure& beam, const VehicleSpec& vehicle,
                                           const SensorLayout& sensors = SensorLayout{});

/// The columns of `n_forces` moving forces crossing `beam`: bridge_probes() (x_front: force 1's),
/// `v<k>_x_front` of each further force k, then the sensor_probes() of `sensors` (one per
/// force: deck_under<k>_*).
std::vector<Probe> moving_force_probes(const BeamStructure& beam, int n_forces,
                                       const SensorLayout& sensors = SensorLayout{});

}  // namespace vbi
