// The vehicle keys made into the library's vehicles: vehicle 1's (vehicle.*) and the further
// vehicles' ([vehicle.N] sections, or the traffic.* lists that are their shorthand), with the
// checks that need more than one key (parameters.hpp).
#include <algorithm>
#include <memory>
#include <type_traits>

#include "vbi/io/parameters.hpp"
#include "vbi/vehicle/multibody_file.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

namespace vbi {

namespace {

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
      throw InputError(
          prefix + "file", "",
          prefix + "model = file needs " + prefix + "file (an INI file of the vehicle)");
    return to_multibody_vehicle(c, prefix, model,
                                keyed_for(prefix, [&] { return read_multibody_file(file); }));
  }
  if (!file.empty())
    throw InputError(
        prefix + "file", file,
        "is read only with " + prefix + "model = file (" + prefix + "model is " + model + ")");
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

VehicleSpec to_vehicle(const RunSpec& p, const std::string& model) {
  return vehicle_with(p.vehicle.changes, "vehicle.", model, p.vehicle.file);
}

namespace {

/// The further vehicles of the traffic.* lists, one entry each (the shorthand of the sections).
std::vector<FurtherVehicleKeys> listed_vehicles(const RunSpec& p) {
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
  consider("traffic.models", p.traffic.models.size());
  consider("traffic.forces", p.traffic.forces.size());
  consider("traffic.speeds", p.traffic.speeds.size());
  consider("traffic.starts", p.traffic.starts.size());
  consider("traffic.start_times", p.traffic.start_times.size());
  consider("traffic.directions", p.traffic.directions.size());
  consider("traffic.accelerations", p.traffic.accelerations.size());
  const std::size_t n =
      n_list > 1 ? n_list : (p.traffic.count ? static_cast<std::size_t>(*p.traffic.count) : n_list);
  if (p.traffic.count && static_cast<std::size_t>(*p.traffic.count) > n)
    throw InputError(
        "traffic.count", std::to_string(*p.traffic.count),
        "at most the " + std::to_string(n) + " further vehicles listed (" + longest + ")");
  const std::size_t present = p.traffic.count ? static_cast<std::size_t>(*p.traffic.count) : n;

  // Each list: one value for every vehicle or one per vehicle.
  const auto check = [&](const char* k, const auto& list) {
    if (list.size() > 1 && list.size() != n) {
      std::string text;
      if constexpr (std::is_same_v<std::decay_t<decltype(list)>, std::vector<double>>)
        text = join_numbers(list, ",");
      else
        text = join(list, ",");
      throw InputError(k, text,
                       "give one value or one per further vehicle (" + std::to_string(n) +
                           " listed: " + longest + ")");
    }
  };
  check("traffic.models", p.traffic.models);
  check("traffic.forces", p.traffic.forces);
  check("traffic.speeds", p.traffic.speeds);
  check("traffic.starts", p.traffic.starts);
  check("traffic.start_times", p.traffic.start_times);
  check("traffic.directions", p.traffic.directions);
  check("traffic.accelerations", p.traffic.accelerations);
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
    v.model = word_at(p.traffic.models, j);
    v.force = at(p.traffic.forces, j);
    v.speed = at(p.traffic.speeds, j);
    v.start = at(p.traffic.starts, j);
    v.start_time = at(p.traffic.start_times, j);
    v.acceleration = at(p.traffic.accelerations, j);
    v.direction = word_at(p.traffic.directions, j);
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

}  // namespace

std::vector<FurtherVehicleKeys> further_vehicles(const RunSpec& p) {
  if (p.further_vehicles.empty()) return listed_vehicles(p);
  if (p.traffic.any_list())
    throw InputError("traffic.models", "",
                     "the further vehicles are [vehicle.N] sections here: give each one's "
                     "values there (vehicle.N.model, vehicle.N.speed, ...), not also as the "
                     "traffic.* lists");
  const std::size_t n = p.further_vehicles.size();
  if (p.traffic.count && static_cast<std::size_t>(*p.traffic.count) > n)
    throw InputError("traffic.count", std::to_string(*p.traffic.count),
                     "at most the " + std::to_string(n) +
                         " further vehicles given ([vehicle.2] .. " + "[vehicle." +
                         std::to_string(n + 1) + "])");
  const std::size_t present = p.traffic.count ? static_cast<std::size_t>(*p.traffic.count) : n;
  return {p.further_vehicles.begin(), p.further_vehicles.begin() + static_cast<long>(present)};
}

std::vector<TrafficMember> to_traffic(const RunSpec& p, const Load& vehicle1,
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
    const std::string model = v.model.empty() ? p.vehicle.model : v.model;
    if (!forces && v.force)
      throw InputError(key_for(j, "force", "traffic.forces"), value_for(j, format_number(*v.force)),
                       "is for moving forces (vehicle.model = moving_force); vehicles weigh what "
                       "their preset weighs");
    if ((model == "moving_force") != forces)
      throw InputError(
          key_for(j, "model", "traffic.models"), value_for(j, model),
          "all vehicles or all moving forces, not a mix (vehicle.model = " + p.vehicle.model + ")");
    TrafficMember m;
    const bool as_vehicle1 =
        model == p.vehicle.model && (v.file.empty() || v.file == p.vehicle.file);
    if (forces) {
      m.load = MovingForceLoad{v.force.value_or(p.vehicle.force.force)};
    } else if (as_vehicle1 && !v.changes.changes_rigid_preset() && !v.changes.gravity) {
      m.load = vehicle1;  // the same vehicle, with the vehicle.* changes
    } else {
      // Its preset or file with its own changes (vehicle 1's too where it is vehicle 1's model);
      // gravity is vehicle 1's unless its own is given.
      VehicleChanges c = as_vehicle1 ? over(p.vehicle.changes, v.changes) : v.changes;
      if (!c.gravity) c.gravity = p.vehicle.changes.gravity;
      const std::string file = !v.file.empty() ? v.file : model == "file" ? p.vehicle.file : "";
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
  if ((n_forward > 0 || n_backward > 1) && !p.traffic.headway)
    throw InputError("traffic.headway", "",
                     sections ? "give each further vehicle's vehicle.N.start, or traffic.headway "
                                "(the front-to-front distance of a convoy) [m]"
                              : "give traffic.starts or traffic.headway (the front-to-front "
                                "distance of a convoy) [m]");
  if (n_forward + n_backward > 0 && p.traffic.headway && !(*p.traffic.headway > longest_vehicle))
    throw InputError("traffic.headway", format_number(*p.traffic.headway),
                     "must exceed the longest vehicle, " + format_number(longest_vehicle) +
                         " m front to last axle (the vehicles of a convoy must not overlap) [m]");
  const double headway = p.traffic.headway.value_or(0.0);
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

SpecError as_written(const SpecError& error, const Config& config) {
  static const std::pair<const char*, const char*> list_fields[] = {
      {"traffic.models", "model"},
      {"traffic.forces", "force"},
      {"traffic.speeds", "speed"},
      {"traffic.starts", "start"},
      {"traffic.start_times", "start_time"},
      {"traffic.directions", "direction"},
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
    if (error.key() == list)
      return SpecError(section + field, value.substr(colon + 2), error.allowed());
  return error;
}

}  // namespace vbi
