#pragma once
/// \file
/// Named vehicles as data: `vehicle.model = quarter_car` picks one of these. The rigid presets
/// (one body on N axles) are entries in vehicle_presets() (src/vehicle/vehicle_presets.cpp), and
/// the other `vehicle.*` keys, where given, change their values; the multibody presets are the
/// files data/vehicles/<name>.ini (compiled in; the format of `vehicle.file`,
/// multibody_file.hpp): adding one is adding a file.
///
/// The quarter and half car are the seed study's two-axle truck (docs/theory.md §1.2, T1/T2):
/// body 16 200 kg, axles 700 kg, k_s 400 kN/m, c_s 10 kN s/m, k_t 1750 kN/m; the half car adds
/// pitch (I = 93 000 kg m²) and 5.5 m between the axles, centre of mass midway.

#include <memory>
#include <string>
#include <vector>

#include "vbi/vehicle/vehicle.hpp"

namespace vbi {

/// The preset a scenario uses unless told otherwise (the seed study's half car).
inline constexpr const char* default_vehicle_preset = "half_car";

struct VehiclePreset {
  std::string name;         ///< the vehicle.model value
  std::string description;  ///< one line for --help
  VehicleSpec spec;  ///< a rigid preset's data; axles empty = given by vehicle.axle_offsets
  /// A multibody preset's file text (data/vehicles/<name>.ini), else nullptr. It is parsed only
  /// when the preset is used (multibody_of): every process start reads the list, few use it.
  const char* multibody_data = nullptr;
};

/// Every preset, in help order.
const std::vector<VehiclePreset>& vehicle_presets();

/// The preset called `name`, or nullptr.
const VehiclePreset* find_vehicle_preset(const std::string& name);

/// A multibody preset's vehicle, parsed on first use (thread-safe); nullptr for a rigid preset.
std::shared_ptr<const MultibodySpec> multibody_of(const VehiclePreset& preset);

/// The preset's vehicle: its spec, with the multibody data parsed for a multibody preset.
VehicleSpec preset_vehicle(const VehiclePreset& preset);

}  // namespace vbi
