// The reading of a configuration into the fields the keys are bound to (their declarations:
// parameter_declarations.cpp), and the conversion of those fields into the library's typed
// specs, with the checks that need more than one key.
#include "vbi/io/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <type_traits>

#include "vbi/io/bridge_table.hpp"
#include "vbi/io/road_file.hpp"
#include "vbi/road/iso8608.hpp"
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
    const std::string declared = numbered_vehicle_key(k);
    if (declared == k) continue;
    const long n = std::stol(k.substr(8, k.find('.', 8) - 8));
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

RunParameters read_parameters(const Config& config) {
  RunParameters p;
  p.further_vehicles.resize(vehicle_section_count(config));
  ParameterList list;
  declare_parameters(list, p);
  // In declaration order, so that the first bad key reported is the same whatever the source.
  for (const ParameterInfo& info : list.infos())
    if (config.has(info.key)) list.set(info.key, config.text(info.key));
  if (p.motion.profile && config.has("vehicle.speed"))
    throw InputError("vehicle.speed_profile", p.motion.profile->source(),
                     "not together with vehicle.speed = '" + config.text("vehicle.speed") +
                         "' (the speed at t = 0 is the profile's at vehicle.start): remove "
                         "vehicle.speed or set vehicle.speed_profile = none");
  apply_speed_profile(p.motion);
  return p;
}

std::vector<std::pair<std::string, std::string>> resolved_keys(const Config& config) {
  RunParameters p;
  p.further_vehicles.resize(vehicle_section_count(config));
  ParameterList list;
  declare_parameters(list, p);
  for (const ParameterInfo& info : list.infos())
    if (config.has(info.key)) list.set(info.key, config.text(info.key));
  // A bridge preset changes the defaults of the keys it sets: report what was used.
  std::vector<std::pair<std::string, std::string>> used;
  if (!p.bridge_preset.empty()) used = list.values();
  const auto preset_value = [&](const std::string& k) -> const std::string* {
    for (const char* set :
         {"bridge.spans", "bridge.youngs_modulus", "bridge.second_moment_of_area", "bridge.mass_per_length"})
      if (k == set)
        for (const auto& [name, text] : used)
          if (name == k) return &text;
    return nullptr;
  };
  std::vector<std::pair<std::string, std::string>> out;
  for (const ParameterInfo& info : list.infos()) {
    if (info.key == "vehicle.speed" && p.motion.profile && !config.has(info.key))
      out.emplace_back(info.key, format_number(p.motion.profile->speed_at(p.motion.start)));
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

SpecError as_written(const SpecError& error, const Config& config) {
  static const std::pair<const char*, const char*> list_fields[] = {
      {"traffic.models", "model"},        {"traffic.forces", "force"},
      {"traffic.speeds", "speed"},        {"traffic.starts", "start"},
      {"traffic.start_times", "start_time"}, {"traffic.directions", "direction"},
      {"traffic.accelerations", "acceleration"}};
  const std::string label = "vehicle ";
  const std::string& value = error.value();
  const std::size_t colon = value.find(": ");
  if (value.rfind(label, 0) != 0 || colon == std::string::npos) return error;
  const std::string number = value.substr(label.size(), colon - label.size());
  const std::string section = "vehicle." + number + ".";
  bool given_as_section = false;
  for (const auto& [k, text] : config.given()) given_as_section |= k.rfind(section, 0) == 0;
  if (!given_as_section) return error;
  for (const auto& [list, field] : list_fields)
    if (error.key() == list) return SpecError(section + field, value.substr(colon + 2), error.allowed());
  return error;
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

/// `keyed` for a vehicle whose keys start with `prefix` (vehicle. or vehicle.N.): a SpecError
/// about a vehicle.* key names that vehicle's own key.
template <class F>
auto keyed_for(const std::string& prefix, F&& f) {
  try {
    return f();
  } catch (const SpecError& e) {
    const std::string vehicle = "vehicle.";
    if (prefix == vehicle || e.key().rfind(vehicle, 0) != 0) throw with_key(e);
    throw InputError(prefix + e.key().substr(vehicle.size()), e.value(), e.allowed());
  }
}

/// A per-axle key: one value for every axle, or one per axle.
std::vector<double> per_axle(const char* k, const std::vector<double>& values,
                             std::size_t n_axles) {
  if (values.size() == 1) return std::vector<double>(n_axles, values.front());
  if (values.size() != n_axles)
    throw InputError(k, join_numbers(values, ","),
                     "give one value or one per axle (" + std::to_string(n_axles) + " axles)");
  return values;
}

}  // namespace

bool VehicleChanges::changes_rigid_preset() const {
  return body_mass || body_pitch_inertia || axle_spacing || !axle_offsets.empty() ||
         !axle_mass.empty() || !suspension_stiffness.empty() || !suspension_damping.empty() ||
         !tyre_stiffness.empty() || !tyre_damping.empty();
}

namespace {

/// A multibody vehicle (a preset's data or a vehicle file): only gravity changes it; the rigid
/// presets' keys are refused (its values are in its file). `prefix`: vehicle. or vehicle.N.
VehicleSpec to_multibody_vehicle(const VehicleChanges& c, const std::string& prefix,
                                 const std::string& model, MultibodySpec spec) {
  const std::vector<std::pair<const char*, bool>> rigid_keys = {
      {"body_mass", c.body_mass.has_value()},
      {"body_pitch_inertia", c.body_pitch_inertia.has_value()},
      {"axle_spacing", c.axle_spacing.has_value()},
      {"axle_offsets", !c.axle_offsets.empty()},
      {"axle_mass", !c.axle_mass.empty()},
      {"suspension_stiffness", !c.suspension_stiffness.empty()},
      {"suspension_damping", !c.suspension_damping.empty()},
      {"tyre_stiffness", !c.tyre_stiffness.empty()},
      {"tyre_damping", !c.tyre_damping.empty()}};
  for (const auto& [k, given] : rigid_keys)
    if (given)
      throw InputError(
          prefix + k, "",
          "changes the rigid presets (quarter_car, half_car, multi_axle) only: " + model +
              " is a multibody vehicle whose values are in its file (" + spec.source + ")");
  if (c.gravity) spec.gravity = *c.gravity;
  VehicleSpec v;
  v.gravity = spec.gravity;
  v.multibody = std::make_shared<const MultibodySpec>(std::move(spec));
  keyed_for(prefix, [&] {
    (void)Vehicle(v);  // the assembly's checks: a mechanism, an axle without load
    return 0;
  });
  return v;
}

/// The preset or file `model` with the changes `c` (keys `prefix` + name).
VehicleSpec vehicle_with(const VehicleChanges& c, const std::string& prefix,
                         const std::string& model, const std::string& file) {
  if (model == "file") {
    if (file.empty())
      throw InputError(prefix + "file", "",
                       prefix + "model = file needs " + prefix +
                           "file (an INI file of the vehicle)");
    return to_multibody_vehicle(c, prefix, model, keyed_for(prefix, [&] { return read_multibody_file(file); }));
  }
  if (!file.empty())
    throw InputError(prefix + "file", file,
                     "is read only with " + prefix + "model = file (" + prefix + "model is " +
                         model + ")");
  const VehiclePreset* preset = find_vehicle_preset(model);
  if (preset == nullptr) throw InputError(prefix + "model", model, "is not a vehicle preset");
  if (const auto multibody = multibody_of(*preset))
    return to_multibody_vehicle(c, prefix, model, *multibody);
  VehicleSpec spec = preset->spec;
  if (c.body_mass) spec.body_mass = *c.body_mass;
  if (c.body_pitch_inertia) spec.body_pitch_inertia = *c.body_pitch_inertia;
  if (c.gravity) spec.gravity = *c.gravity;
  // The axle positions: the offsets if given (not for a vehicle without pitch, whose one axle is
  // under the centre of mass), else a two-axle preset's spacing, else the preset's own.
  const std::string offsets_key = prefix + "axle_offsets";
  std::vector<double> offsets;
  if (spec.pitch && !c.axle_offsets.empty()) {
    offsets = c.axle_offsets;
    if (spec.axles.size() == 2 && offsets.size() != 2)
      throw InputError(offsets_key, join_numbers(offsets, ","),
                       model + " has two axles; use multi_axle for more");
    if (offsets.size() < 2)
      throw InputError(offsets_key, join_numbers(offsets, ","), "needs at least two axles");
  } else if (spec.pitch && spec.axles.size() == 2 && c.axle_spacing) {
    offsets = {*c.axle_spacing / 2, -*c.axle_spacing / 2};
  } else if (spec.axles.empty()) {
    throw InputError(offsets_key, "", model + " needs the list of axle offsets [m]");
  }
  if (!offsets.empty()) {
    const Axle like = spec.axles.empty() ? find_vehicle_preset("quarter_car")->spec.axles.front()
                                         : spec.axles.front();
    spec.axles.assign(offsets.size(), like);
    for (std::size_t i = 0; i < offsets.size(); ++i) spec.axles[i].offset = offsets[i];
  }
  const std::size_t n = spec.axles.size();
  const auto apply = [&](const char* k, const std::vector<double>& values, double Axle::*field) {
    if (values.empty()) return;
    const std::vector<double> v = per_axle((prefix + k).c_str(), values, n);
    for (std::size_t i = 0; i < n; ++i) spec.axles[i].*field = v[i];
  };
  apply("axle_mass", c.axle_mass, &Axle::unsprung_mass);
  apply("suspension_stiffness", c.suspension_stiffness, &Axle::suspension_stiffness);
  apply("suspension_damping", c.suspension_damping, &Axle::suspension_damping);
  apply("tyre_stiffness", c.tyre_stiffness, &Axle::tyre_stiffness);
  apply("tyre_damping", c.tyre_damping, &Axle::tyre_damping);
  keyed_for(prefix, [&] {
    validate(spec);
    return 0;
  });
  return spec;
}

}  // namespace

VehicleSpec to_vehicle(const RunParameters& p, const std::string& model) {
  return vehicle_with(p.vehicle_changes, "vehicle.", model, p.vehicle_file);
}

namespace {

/// The further vehicles of the traffic.* lists, one entry each (the shorthand of the sections).
std::vector<FurtherVehicleKeys> listed_vehicles(const RunParameters& p) {
  // How many vehicles are listed: the longest list; lists of one value (or none) with
  // traffic.count give that many.
  std::size_t n_list = 0;
  const char* longest = "traffic.count";
  const auto consider = [&](const char* k, std::size_t n) {
    if (n > n_list) {
      n_list = n;
      longest = k;
    }
  };
  consider("traffic.models", p.traffic_models.size());
  consider("traffic.forces", p.traffic_forces.size());
  consider("traffic.speeds", p.traffic_speeds.size());
  consider("traffic.starts", p.traffic_starts.size());
  consider("traffic.start_times", p.traffic_start_times.size());
  consider("traffic.directions", p.traffic_directions.size());
  consider("traffic.accelerations", p.traffic_accelerations.size());
  const std::size_t n =
      n_list > 1 ? n_list : (p.traffic_count ? static_cast<std::size_t>(*p.traffic_count) : n_list);
  if (p.traffic_count && static_cast<std::size_t>(*p.traffic_count) > n)
    throw InputError(
        "traffic.count", std::to_string(*p.traffic_count),
        "at most the " + std::to_string(n) + " further vehicles listed (" + longest + ")");
  const std::size_t present = p.traffic_count ? static_cast<std::size_t>(*p.traffic_count) : n;

  // Each list: one value for every vehicle or one per vehicle.
  const auto check = [&](const char* k, const auto& list) {
    if (list.size() > 1 && list.size() != n) {
      std::string text;
      for (const auto& v : list) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>)
          text += (text.empty() ? "" : ",") + format_number(v);
        else
          text += (text.empty() ? "" : ",") + v;
      }
      throw InputError(k, text,
                       "give one value or one per further vehicle (" + std::to_string(n) +
                           " listed: " + longest + ")");
    }
  };
  check("traffic.models", p.traffic_models);
  check("traffic.forces", p.traffic_forces);
  check("traffic.speeds", p.traffic_speeds);
  check("traffic.starts", p.traffic_starts);
  check("traffic.start_times", p.traffic_start_times);
  check("traffic.directions", p.traffic_directions);
  check("traffic.accelerations", p.traffic_accelerations);
  const auto at = [](const auto& list, std::size_t j) -> std::optional<double> {
    if (list.empty()) return std::nullopt;
    return list.size() == 1 ? list.front() : list[j];
  };
  const auto word_at = [](const std::vector<std::string>& list, std::size_t j) {
    return list.empty() ? std::string() : list.size() == 1 ? list.front() : list[j];
  };
  std::vector<FurtherVehicleKeys> out(present);
  for (std::size_t j = 0; j < present; ++j) {
    FurtherVehicleKeys& v = out[j];
    v.model = word_at(p.traffic_models, j);
    v.force = at(p.traffic_forces, j);
    v.speed = at(p.traffic_speeds, j);
    v.start = at(p.traffic_starts, j);
    v.start_time = at(p.traffic_start_times, j);
    v.acceleration = at(p.traffic_accelerations, j);
    v.direction = word_at(p.traffic_directions, j);
  }
  return out;
}

/// Each change of `own` where given, else that of `base`.
VehicleChanges over(const VehicleChanges& base, const VehicleChanges& own) {
  VehicleChanges c = base;
  const auto take = [](auto& to, const auto& from, bool given) {
    if (given) to = from;
  };
  take(c.body_mass, own.body_mass, own.body_mass.has_value());
  take(c.body_pitch_inertia, own.body_pitch_inertia, own.body_pitch_inertia.has_value());
  take(c.axle_spacing, own.axle_spacing, own.axle_spacing.has_value());
  take(c.gravity, own.gravity, own.gravity.has_value());
  take(c.axle_offsets, own.axle_offsets, !own.axle_offsets.empty());
  take(c.axle_mass, own.axle_mass, !own.axle_mass.empty());
  take(c.suspension_stiffness, own.suspension_stiffness, !own.suspension_stiffness.empty());
  take(c.suspension_damping, own.suspension_damping, !own.suspension_damping.empty());
  take(c.tyre_stiffness, own.tyre_stiffness, !own.tyre_stiffness.empty());
  take(c.tyre_damping, own.tyre_damping, !own.tyre_damping.empty());
  return c;
}

bool any_traffic_list(const RunParameters& p) {
  return !p.traffic_models.empty() || !p.traffic_forces.empty() || !p.traffic_speeds.empty() ||
         !p.traffic_starts.empty() || !p.traffic_start_times.empty() ||
         !p.traffic_directions.empty() || !p.traffic_accelerations.empty();
}

}  // namespace

std::vector<FurtherVehicleKeys> further_vehicles(const RunParameters& p) {
  if (p.further_vehicles.empty()) return listed_vehicles(p);
  if (any_traffic_list(p))
    throw InputError("traffic.models", "",
                     "the further vehicles are [vehicle.N] sections here: give each one's "
                     "values there (vehicle.N.model, vehicle.N.speed, ...), not also as the "
                     "traffic.* lists");
  const std::size_t n = p.further_vehicles.size();
  if (p.traffic_count && static_cast<std::size_t>(*p.traffic_count) > n)
    throw InputError("traffic.count", std::to_string(*p.traffic_count),
                     "at most the " + std::to_string(n) + " further vehicles given ([vehicle.2] .. " +
                         "[vehicle." + std::to_string(n + 1) + "])");
  const std::size_t present = p.traffic_count ? static_cast<std::size_t>(*p.traffic_count) : n;
  return {p.further_vehicles.begin(), p.further_vehicles.begin() + static_cast<long>(present)};
}

std::vector<TrafficMember> to_traffic(const RunParameters& p, const Load& vehicle1,
                                      const VehicleMotion& motion1, double bridge_length) {
  const std::vector<FurtherVehicleKeys> further = further_vehicles(p);
  // An error names the key the user wrote: vehicle.N.<field>, or its list (the value labelled).
  const bool sections = !p.further_vehicles.empty();
  const auto key_for = [&](std::size_t j, const char* field, const char* list) {
    return sections ? "vehicle." + std::to_string(j + 2) + "." + field : std::string(list);
  };
  const auto value_for = [&](std::size_t j, const std::string& value) {
    return sections ? value : "vehicle " + std::to_string(j + 2) + ": " + value;
  };
  const bool forces = std::holds_alternative<MovingForceLoad>(vehicle1);
  std::vector<TrafficMember> out;
  double longest_vehicle = load_length(vehicle1);
  for (std::size_t j = 0; j < further.size(); ++j) {
    const FurtherVehicleKeys& v = further[j];
    const std::string model = v.model.empty() ? p.vehicle_model : v.model;
    if (!forces && v.force)
      throw InputError(key_for(j, "force", "traffic.forces"),
                       value_for(j, format_number(*v.force)),
                       "is for moving forces (vehicle.model = moving_force); vehicles weigh what "
                       "their preset weighs");
    if ((model == "moving_force") != forces)
      throw InputError(
          key_for(j, "model", "traffic.models"), value_for(j, model),
          "all vehicles or all moving forces, not a mix (vehicle.model = " + p.vehicle_model + ")");
    TrafficMember m;
    const bool as_vehicle1 = model == p.vehicle_model && (v.file.empty() || v.file == p.vehicle_file);
    if (forces) {
      m.load = MovingForceLoad{v.force.value_or(p.force.force)};
    } else if (as_vehicle1 && !v.changes.changes_rigid_preset() && !v.changes.gravity) {
      m.load = vehicle1;  // the same vehicle, with the vehicle.* changes
    } else {
      // Its preset or file with its own changes (vehicle 1's too where it is vehicle 1's model);
      // gravity is vehicle 1's unless its own is given.
      VehicleChanges c = as_vehicle1 ? over(p.vehicle_changes, v.changes) : v.changes;
      if (!c.gravity) c.gravity = p.vehicle_changes.gravity;
      const std::string file = !v.file.empty() ? v.file : model == "file" ? p.vehicle_file : "";
      const VehiclePreset* preset = model == "file" ? nullptr : find_vehicle_preset(model);
      if (!sections && preset != nullptr && preset->multibody_data == nullptr &&
          preset->spec.axles.empty())
        throw InputError("traffic.models", value_for(j, model),
                         "needs its axle offsets, which only vehicle 1 has (vehicle.axle_offsets): "
                         "give it as vehicle.model too, a [vehicle.N] section, or another preset");
      m.load = vehicle_with(c, sections ? "vehicle." + std::to_string(j + 2) + "." : "vehicle.",
                            model, file);
    }
    longest_vehicle = std::max(longest_vehicle, load_length(m.load));
    m.motion.speed = v.speed.value_or(motion1.speed);
    m.motion.acceleration = v.acceleration.value_or(0.0);
    m.motion.start_time = v.start_time.value_or(0.0);
    m.motion.direction = v.direction == "backward" ? Direction::backward : Direction::forward;
    out.push_back(std::move(m));
  }
  // The starts: given, or a convoy at the headway behind vehicle 1 (forward) and from the mirror
  // of vehicle 1's start on (backward), of the vehicles whose start is not given.
  std::size_t n_forward = 0, n_backward = 0;
  for (std::size_t j = 0; j < out.size(); ++j)
    if (!further[j].start)
      (out[j].motion.direction == Direction::forward ? n_forward : n_backward) += 1;
  if ((n_forward > 0 || n_backward > 1) && !p.traffic_headway)
    throw InputError("traffic.headway", "",
                     sections ? "give each further vehicle's vehicle.N.start, or traffic.headway "
                                "(the front-to-front distance of a convoy) [m]"
                              : "give traffic.starts or traffic.headway (the front-to-front "
                                "distance of a convoy) [m]");
  if (n_forward + n_backward > 0 && p.traffic_headway && !(*p.traffic_headway > longest_vehicle))
    throw InputError("traffic.headway", format_number(*p.traffic_headway),
                     "must exceed the longest vehicle, " + format_number(longest_vehicle) +
                         " m front to last axle (the vehicles of a convoy must not overlap) [m]");
  const double headway = p.traffic_headway.value_or(0.0);
  std::size_t forward = 0, backward = 0;
  for (std::size_t j = 0; j < out.size(); ++j) {
    VehicleMotion& motion = out[j].motion;
    if (further[j].start)
      motion.start = *further[j].start;
    else if (motion.direction == Direction::forward)
      motion.start = motion1.start - static_cast<double>(++forward) * headway;
    else
      motion.start = bridge_length - motion1.start + static_cast<double>(backward++) * headway;
  }
  return out;
}

namespace {

IntegratorOptions integrator_options(const RunParameters& p) {
  if (p.integrator == "newmark") return p.newmark;
  if (p.integrator == "ida") return p.ida;
  return p.wilson;
}

RoadSpec to_road(const RunParameters& p) {
  RoadSpec road;
  road.footprint = p.road_footprint;
  if (!(p.iso.n_min < p.iso.n_max))
    throw InputError("road.n_min", format_number(p.iso.n_min),
                     "needs 0 < road.n_min < road.n_max [cycles/m]");
  if (p.road_profile == "iso8608") {
    Iso8608RoadSource iso{p.iso};
    iso.iso.psd_level =
        p.road_psd_level ? *p.road_psd_level : iso8608_class_level(p.road_class.front());
    road.source = iso;
  } else if (p.road_profile == "file") {
    if (p.road_file.empty())
      throw InputError("road.file", "", "road.profile = file needs road.file (CSV x_m,elevation_m)");
    try {
      road.source = MeasuredRoadSource{
          std::make_shared<const MeasuredProfile>(read_road_file(p.road_file)), p.iso.dx};
    } catch (const RoadFileError& e) {
      throw InputError("road.file", p.road_file, e.what());
    }
  }
  return road;
}

}  // namespace

Scenario to_scenario(const RunParameters& p, const RoadSpec& reuse_road) {
  if (p.road_profile != "file") return to_scenario(p);
  RunParameters smooth = p;
  smooth.road_profile = "smooth";
  Scenario s = to_scenario(smooth);
  s.road.source = reuse_road.source;
  return s;
}

Scenario to_scenario(const RunParameters& p) {
  Scenario s;
  s.beam = p.beam;
  s.damping = p.damping;
  keyed([&] {
    validate(s.beam);
    validate(s.damping);
    return 0;
  });
  if (p.vehicle_model == "moving_force")
    s.load = p.force;
  else
    s.load = to_vehicle(p, p.vehicle_model);
  s.motion = p.motion;
  apply_speed_profile(s.motion);
  s.traffic = to_traffic(p, s.load, s.motion, s.beam.total_length());
  s.road = to_road(p);
  s.solver.integrator = integrator_options(p);
  s.solver.dt = p.dt;
  if (p.end_time) s.solver.end_time = *p.end_time;
  s.sensors = p.sensors;
  s.sensors.all_vehicle_dofs = p.vehicle_dofs == "all";
  s.sensors.quantities.clear();
  for (const std::string& name : p.sensor_quantities)
    for (SensorQuantity q : all_sensor_quantities)
      if (name == suffix(q) && std::find(s.sensors.quantities.begin(), s.sensors.quantities.end(),
                                         q) == s.sensors.quantities.end())
        s.sensors.quantities.push_back(q);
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

std::vector<std::string> output_signals(const RunParameters& p) { return p.output_psd; }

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
