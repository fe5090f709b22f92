#include "vbi/vehicle/vehicle_presets.hpp"

#include <map>
#include <memory>
#include <mutex>
#include <sstream>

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

/// The `description = ...` line of a vehicle file, read without parsing the file (the list of
/// presets is built at every process start).
std::string description_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("description", 0) != 0) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const auto start = line.find_first_not_of(" \t", eq + 1);
    return start == std::string::npos ? std::string() : line.substr(start);
  }
  return {};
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
      VehiclePreset p;
      p.name = name;
      p.description = description_line(text);
      p.multibody_data = text;
      all.push_back(p);
    }
    return all;
  }();
  return with_files;
}

std::shared_ptr<const MultibodySpec> multibody_of(const VehiclePreset& preset) {
  if (preset.multibody_data == nullptr) return nullptr;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const MultibodySpec>> parsed;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& spec = parsed[preset.name];
  if (!spec)
    spec = std::make_shared<const MultibodySpec>(
        parse_multibody(preset.multibody_data, "data/vehicles/" + preset.name + ".ini"));
  return spec;
}

VehicleSpec preset_vehicle(const VehiclePreset& preset) {
  VehicleSpec spec = preset.spec;
  if (auto multibody = multibody_of(preset)) {
    spec.gravity = multibody->gravity;
    spec.multibody = std::move(multibody);
  }
  return spec;
}

const VehiclePreset* find_vehicle_preset(const std::string& name) {
  for (const VehiclePreset& p : vehicle_presets())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace vbi
