// The vehicle keys (vehicle.* of vehicle 1, vehicle.<n>.* of a further vehicle), declared beside
// the values they set (vehicle_keys.hpp). Turning them into VehicleSpecs, with the checks that
// need the preset or file, is io's (vehicle_parameters.cpp): a vehicle file is read there.
#include "vbi/vehicle/vehicle_keys.hpp"

#include <memory>
#include <stdexcept>
#include <utility>

#include "vbi/core/error.hpp"
#include "vbi/core/xy_file.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

namespace {

std::shared_ptr<const SpeedProfile> read_speed_profile(const std::string& path) {
  if (trim(path).empty() || trim(path) == "none") return nullptr;
  try {
    XyData data = read_xy_file(path, "x_m", "speed_m_s");
    return std::make_shared<const SpeedProfile>(data.x, data.y, path);
  } catch (const XyFileError& e) {
    throw InputError("vehicle.speed_profile", path, e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError("vehicle.speed_profile", path, e.what());
  }
}

}  // namespace

std::vector<std::string> vehicle_model_names() {
  std::vector<std::string> names{"moving_force"};
  for (const VehiclePreset& p : vehicle_presets()) names.push_back(p.name);
  names.push_back("file");
  return names;
}

std::vector<std::string> vehicle_preset_names() {
  std::vector<std::string> names;
  for (const VehiclePreset& p : vehicle_presets()) names.push_back(p.name);
  return names;
}

bool VehicleChanges::changes_rigid_preset() const {
  return body_mass || body_pitch_inertia || axle_spacing || !axle_offsets.empty() ||
         !axle_mass.empty() || !suspension_stiffness.empty() || !suspension_damping.empty() ||
         !tyre_stiffness.empty() || !tyre_damping.empty();
}

void declare_vehicle_keys(ParameterList& l, VehicleKeys& v) {
  std::string models = "moving_force (a constant force, no dynamics)";
  for (const VehiclePreset& preset : vehicle_presets())
    models += "; " + preset.name + ": " + preset.description;
  models += "; file: the multibody vehicle of vehicle.file";
  l.add_choice("vehicle.model", v.model, models, vehicle_model_names());
  l.add_file(
      "vehicle.file", v.file,
      "vehicle.model = file: an INI file of [body.NAME], [axle.NAME], [spring.NAME] and "
      "[hinge.NAME] sections (docs/interface.md, Vehicle files; data/vehicles/ has examples)");
  l.add("vehicle.speed", v.motion.speed, "m/s",
        "speed at t = 0 (constant unless vehicle.acceleration is given)", Range::positive());
  l.add("vehicle.start", v.motion.start, "m",
        "front-axle position at t = 0 (x = 0 is the left support, negative = on the approach "
        "road); a vehicle with axles on the bridge starts in the coupled static equilibrium, a "
        "moving force starts at <= 0");
  l.add("vehicle.acceleration", v.motion.acceleration, "m/s^2",
        "constant acceleration from vehicle.speed at t = 0 (negative = braking; the vehicle must "
        "leave the bridge before it stops); the convective terms use the current speed, braking "
        "forces on the deck are not modelled");
  ParameterInfo speed_profile{
      "vehicle.speed_profile", "", "",
      "none, or a CSV x_m,speed_m_s: at least 2 rows, x increasing, speeds > 0; not with "
      "vehicle.speed or vehicle.acceleration",
      "the front axle's speed v(x) over its position x (as vehicle.start), linear between "
      "the rows, the end values before the first and after the last; the speed at t = 0 is "
      "v(vehicle.start)"};
  speed_profile.is_file_path = true;
  l.declare(
      std::move(speed_profile),
      [&v](const std::string& text) { v.motion.profile = read_speed_profile(text); },
      [&v] { return v.motion.profile ? v.motion.profile->source() : std::string(); });
  l.add("vehicle.force", v.force.force, "N", "moving_force only: the force, downward");
  declare_vehicle_changes(l, v.changes, "vehicle.", "");
}

void declare_vehicle_changes(ParameterList& l, VehicleChanges& c, const std::string& prefix,
                             const std::string& of_vehicle) {
  // of_vehicle: "" for vehicle 1, "vehicle N: " in front of a further vehicle's help.
  const std::string& lead = of_vehicle;
  const std::string preset = "preset";
  const auto k = [&](const char* name) { return prefix + name; };
  l.add(k("body_mass"), c.body_mass, "kg", lead + "sprung mass", Range::positive(), preset);
  l.add(k("body_pitch_inertia"), c.body_pitch_inertia, "kg m^2",
        lead + "pitch inertia of a pitching body", Range::positive(), preset);
  l.add(k("axle_spacing"), c.axle_spacing, "m",
        lead + "half_car: front-to-rear axle distance, centre of mass midway unless " + prefix +
            "axle_offsets is given",
        Range::positive(), preset);
  l.add(k("axle_offsets"), c.axle_offsets, "m",
        lead + "signed distance of each axle ahead of the body's centre of mass, front first " +
            "(overrides " + prefix + "axle_spacing; not used by quarter_car)");
  l.add(k("axle_mass"), c.axle_mass, "kg",
        lead + "unsprung mass per axle, one value or a list front to rear", Range::positive());
  l.add(k("suspension_stiffness"), c.suspension_stiffness, "N/m", lead + "one value or a list",
        Range::positive());
  l.add(k("suspension_damping"), c.suspension_damping, "N s/m", lead + "one value or a list",
        Range::non_negative());
  l.add(k("tyre_stiffness"), c.tyre_stiffness, "N/m", lead + "one value or a list",
        Range::positive());
  l.add(k("tyre_damping"), c.tyre_damping, "N s/m", lead + "one value or a list",
        Range::non_negative());
  l.add(k("gravity"), c.gravity, "m/s^2",
        lead + "acceleration of gravity (static axle loads)" +
            (lead.empty() ? "; also the further vehicles' unless their own is given"
                          : " (default vehicle.gravity, else the preset's)"),
        Range::positive(), preset);
}

void declare_further_vehicle_keys(ParameterList& l, FurtherVehicleKeys& v,
                                  const std::string& number) {
  const std::string prefix = "vehicle." + number + ".";
  const std::string lead = "vehicle " + number + ": ";
  const auto k = [&](const char* name) { return prefix + name; };
  l.add_choice(k("model"), v.model,
               lead + "a further vehicle, section [vehicle." + number +
                   "] (numbered 2, 3, ... in order; instead of the traffic.* lists): a "
                   "vehicle.model choice (default vehicle.model; the same model is vehicle 1's "
                   "vehicle with its vehicle.* changes, another its preset with its own)",
               vehicle_model_names());
  l.add_file(k("file"), v.file, lead + "model = file: its vehicle file (default vehicle.file)");
  l.add(k("force"), v.force, "N", lead + "moving_force: its force, downward", Range{},
        "vehicle.force");
  l.add(k("speed"), v.speed, "m/s", lead + "speed at its start", Range::positive(),
        "vehicle.speed");
  l.add(k("start"), v.start, "m",
        lead +
            "front-axle position at t = 0 (default: its place in a convoy of the vehicles "
            "without a start, at traffic.headway)",
        Range{}, "convoy");
  l.add(k("start_time"), v.start_time, "s",
        lead + "time it starts from its start position, standing there until then",
        Range::non_negative(), "0");
  l.add(k("acceleration"), v.acceleration, "m/s^2",
        lead + "constant acceleration from its start (negative = braking)", Range{}, "0");
  l.add_choice(k("direction"), v.direction,
               lead +
                   "forward (left to right, the default) or backward (right to left: its "
                   "front axle leads towards x = 0)",
               {"forward", "backward"});
  declare_vehicle_changes(l, v.changes, prefix, lead);
}

}  // namespace vbi
