// The reading of a configuration into the fields the keys are bound to (their declarations:
// parameter_declarations.cpp), and the conversion of those fields into the library's typed
// specs, with the checks that need more than one key (the vehicles' and the traffic's:
// vehicle_parameters.cpp).
#include "vbi/io/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <type_traits>

#include "vbi/io/bridge_table.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/road/road_file.hpp"
#include "vbi/structure/modal_analysis.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/vehicle/multibody_file.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

namespace {

/// With a speed profile: refuses vehicle.acceleration beside it, and sets vehicle.speed to the
/// speed at t = 0, v(vehicle.start).
void apply_speed_profile(VehicleMotion& motion) {
  if (!motion.profile) return;
  if (motion.acceleration != 0.0)
    throw InputError(
        "vehicle.speed_profile", motion.profile->source(),
        "not together with vehicle.acceleration = " + format_number(motion.acceleration) +
            " (the profile gives the speed everywhere): vehicle.acceleration = 0 or "
            "vehicle.speed_profile = none");
  motion.speed = motion.profile->speed_at(motion.start);
}

}  // namespace

std::size_t vehicle_section_count(const Config& config) {
  std::set<long> numbers;
  for (const auto& [k, text] : config.given()) {
    const std::string number = further_vehicle_number(k);
    if (number.empty()) continue;
    // vehicle.02.speed would name no declared key (vehicle.2.speed) and be left unread.
    if (number.size() > 1 && number.front() == '0')
      throw InputError(k, text,
                       "write the vehicle's number without a leading zero (vehicle." +
                           std::to_string(std::stol(number.substr(0, 5))) + ".)");
    // Compared as text first: a number of 20 digits must not overflow a long.
    const long n = number.size() > 5 ? 100000 : std::stol(number);
    if (n < 2)
      throw InputError(k, text,
                       "vehicle 1 is the [vehicle] section (vehicle.*); the further vehicles are "
                       "[vehicle.2], [vehicle.3], ...");
    if (n > 1001)
      throw InputError(k, text, "at most 1000 further vehicles ([vehicle.2] .. [vehicle.1001])");
    numbers.insert(n);
  }
  long expected = 2;
  for (long n : numbers) {
    if (n != expected)
      throw InputError("vehicle." + std::to_string(n), "",
                       "there is no [vehicle." + std::to_string(expected) +
                           "]: number the further vehicles 2, 3, ... without a gap");
    ++expected;
  }
  return numbers.size();
}

RunSpec read_parameters(const Config& config) {
  RunSpec p;
  p.further_vehicles.resize(vehicle_section_count(config));
  ParameterList list;
  declare_parameters(list, p);
  // In declaration order, so that the first bad key reported is the same whatever the source.
  for (const ParameterInfo& info : list.infos())
    if (config.has(info.key)) list.set(info.key, config.text(info.key));
  if (p.vehicle.motion.profile && config.has("vehicle.speed"))
    throw InputError("vehicle.speed_profile", p.vehicle.motion.profile->source(),
                     "not together with vehicle.speed = '" + config.text("vehicle.speed") +
                         "' (the speed at t = 0 is the profile's at vehicle.start): remove "
                         "vehicle.speed or set vehicle.speed_profile = none");
  apply_speed_profile(p.vehicle.motion);
  return p;
}

std::vector<std::pair<std::string, std::string>> resolved_keys(const Config& config) {
  RunSpec p;
  p.further_vehicles.resize(vehicle_section_count(config));
  ParameterList list;
  declare_parameters(list, p);
  for (const ParameterInfo& info : list.infos())
    if (config.has(info.key)) list.set(info.key, config.text(info.key));
  // A bridge preset changes the defaults of the keys it sets: report what was used.
  std::vector<std::pair<std::string, std::string>> used;
  if (!p.bridge_table.preset.empty()) used = list.values();
  const auto preset_value = [&](const std::string& k) -> const std::string* {
    for (const char* set : {"bridge.spans", "bridge.youngs_modulus", "bridge.second_moment_of_area",
                            "bridge.mass_per_length"})
      if (k == set)
        for (const auto& [name, text] : used)
          if (name == k) return &text;
    return nullptr;
  };
  std::vector<std::pair<std::string, std::string>> out;
  for (const ParameterInfo& info : list.infos()) {
    if (info.key == "vehicle.speed" && p.vehicle.motion.profile && !config.has(info.key))
      out.emplace_back(info.key,
                       format_number(p.vehicle.motion.profile->speed_at(p.vehicle.motion.start)));
    else if (config.has(info.key))
      out.emplace_back(info.key, config.text(info.key));  // as the user wrote it
    else if (const std::string* text = preset_value(info.key))
      out.emplace_back(info.key, *text);
    else if (!info.default_text.empty() && info.default_text != "preset")
      out.emplace_back(info.key, info.default_text);
  }
  return out;
}

InputError with_key(const SpecError& error) {
  return InputError(error.key(), error.value(), error.allowed());
}

namespace {

/// Runs `f`, turning a SpecError into the InputError naming its key.
template <class F>
auto keyed(F&& f) {
  try {
    return f();
  } catch (const SpecError& e) {
    throw with_key(e);
  }
}

}  // namespace

Scenario to_scenario(const RunSpec& p, const RoadSpec& reuse_road) {
  if (p.road.profile != "file") return to_scenario(p);
  RunSpec smooth = p;
  smooth.road.profile = "smooth";
  Scenario s = to_scenario(smooth);
  s.road.source = reuse_road.source;
  return s;
}

Scenario to_scenario(const RunSpec& p) {
  Scenario s;
  s.beam = p.beam;
  s.damping = p.damping;
  keyed([&] {
    validate(s.beam);
    validate(s.damping);
    return 0;
  });
  if (p.vehicle.model == "moving_force")
    s.load = p.vehicle.force;
  else
    s.load = to_vehicle(p, p.vehicle.model);
  s.motion = p.vehicle.motion;
  apply_speed_profile(s.motion);
  s.traffic = to_traffic(p, s.load, s.motion, s.beam.total_length());
  s.road = to_road_spec(p.road);
  s.solver = to_solver_spec(p.solver);
  s.sensors = p.sensors;
  const bool strain = std::find(s.sensors.quantities.begin(), s.sensors.quantities.end(),
                                SensorQuantity::strain) != s.sensors.quantities.end();
  if (strain && !p.sensors.sensors.empty() && !(p.sensors.fibre_distance != 0.0))
    throw InputError("output.sensor_quantities", "strain",
                     "strain needs output.fibre_distance (the fibre's distance below the neutral "
                     "axis [m], not 0)");
  for (const BridgeSensor& sensor : s.sensors.sensors)
    if (!(sensor.x >= 0.0 && sensor.x <= s.beam.total_length()))
      throw InputError("output.sensors", sensor.name + ":" + format_number(sensor.x),
                       "the sensor must lie on the deck, within [0, " +
                           format_number(s.beam.total_length()) + "] m");
  return s;
}

std::vector<std::string> output_signals(const RunSpec& p) { return p.output_psd; }

Scenario read_scenario(const Config& config) { return to_scenario(read_parameters(config)); }

std::string parameter_table_markdown() {
  std::string out = "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
  // A `|` inside a cell (the choices a | b) would end it: markdown reads `\|` as the character.
  const auto cell = [](std::string text) {
    for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
      text.replace(at, 1, "\\|");
    return text;
  };
  for (const ParameterInfo& i : parameter_infos()) {
    out += "| `" + i.key + "` | " + i.unit + " | " +
           (i.default_text.empty() ? "" : "`" + cell(i.default_text) + "`") + " | " +
           cell(i.allowed) + " | " + cell(i.help) + " |\n";
  }
  out +=
      "\nVehicle presets (`vehicle.model`; the `vehicle.*` keys marked `preset` change their "
      "values):\n\n| preset | body mass [kg] | pitch inertia [kg m^2] | axle offsets [m] | "
      "axle mass [kg] | k_s [N/m] | c_s [N s/m] | k_t [N/m] | c_t [N s/m] |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const VehiclePreset& v : vehicle_presets()) {
    std::vector<double> offsets;
    if (v.multibody_data != nullptr) {
      out += "| `" + v.name + "` | multibody: data/vehicles/" + v.name +
             ".ini (docs/interface.md, Vehicle files) | | | | | | | |\n";
      continue;
    }
    for (const Axle& a : v.spec.axles) offsets.push_back(a.offset);
    const Axle a = v.spec.axles.empty() ? find_vehicle_preset("quarter_car")->spec.axles.front()
                                        : v.spec.axles.front();
    out += "| `" + v.name + "` | " + format_number(v.spec.body_mass) + " | " +
           (v.spec.pitch ? format_number(v.spec.body_pitch_inertia) : std::string("-")) + " | " +
           (offsets.empty() ? std::string("vehicle.axle_offsets") : join_numbers(offsets, ", ")) +
           " | " + format_number(a.unsprung_mass) + " | " + format_number(a.suspension_stiffness) +
           " | " + format_number(a.suspension_damping) + " | " + format_number(a.tyre_stiffness) +
           " | " + format_number(a.tyre_damping) + " |\n";
  }
  return out;
}

}  // namespace vbi
