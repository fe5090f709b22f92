#include "vbi/vehicle/vehicle_presets.hpp"

#include <memory>

#include "vbi/vehicle/multibody_file.hpp"
#include "vehicle_files_data.hpp"

namespace vbi {
namespace {

/// The seed study's truck axle: 700 kg, k_s 400 kN/m, c_s 10 kN s/m, k_t 1750 kN/m, no tyre damping.
Axle seed_axle(double offset) { return Axle{offset, 700.0, 4e5, 1e4, 1.75e6, 0.0}; }

VehicleSpec seed_body(bool pitch, std::vector<Axle> axles) {
  VehicleSpec spec;
  spec.body_mass = 16200.0;
  spec.body_pitch_inertia = 93000.0;
  spec.pitch = pitch;
  spec.axles = std::move(axles);
  spec.gravity = 9.81;
  return spec;
}

}  // namespace

const std::vector<VehiclePreset>& vehicle_presets() {
  static const std::vector<VehiclePreset> presets = {
      {"quarter_car", "one axle under a body without pitch (T1)", seed_body(false, {seed_axle(0)})},
      {"half_car", "two axles 5.5 m apart under a pitching body, centre of mass midway (T2)",
       seed_body(true, {seed_axle(2.75), seed_axle(-2.75)})},
      {"multi_axle", "a pitching body on the axles of vehicle.axle_offsets (seed-study values)",
       seed_body(true, {})},
  };
  static const std::vector<VehiclePreset> with_files = [] {
    std::vector<VehiclePreset> all = presets;
    // The multibody presets are data (data/vehicles/<name>.ini, the format of vehicle.file).
    for (const auto& [name, text] : builtin_vehicle_files) {
      VehicleSpec spec;
      spec.multibody = std::make_shared<const MultibodySpec>(
          parse_multibody(text, std::string("data/vehicles/") + name + ".ini"));
      spec.gravity = spec.multibody->gravity;
      all.push_back({name, multibody_description(text), spec});
    }
    return all;
  }();
  return with_files;
}

const VehiclePreset* find_vehicle_preset(const std::string& name) {
  for (const VehiclePreset& p : vehicle_presets())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace vbi
