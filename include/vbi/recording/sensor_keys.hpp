#pragma once
/// \file
/// The keys of the bridge's own sensors (output.sensors, output.sensor_quantities,
/// output.fibre_distance, output.under_wheels, output.vehicle_dofs, output.static_response;
/// docs/interface.md), declared beside the SensorLayout they set.

#include "vbi/core/parameter_list.hpp"
#include "vbi/recording/sensor_layout.hpp"

namespace vbi {

/// Binds the sensor keys to `layout` (its values are the defaults).
void declare_sensor_keys(ParameterList& list, SensorLayout& layout);

}  // namespace vbi
