#include "vbi/io/run_manifest.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "vbi/core/version.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {

namespace {

using json = nlohmann::ordered_json;

/// The elements a set of ranges or a profile reaches, with the factor it gives each.
json element_factors(const BeamStructure& beam, const std::vector<DamageRange>& ranges,
                     const FactorProfile& profile) {
  std::vector<int> elements;
  std::vector<double> factors;
  const std::vector<double>& x = beam.node_positions();
  for (int e = 0; e < beam.n_elements(); ++e) {
    const double f = element_factor(ranges, profile, x[e], x[e + 1]);
    if (f != 1.0) {
      elements.push_back(e);
      factors.push_back(f);
    }
  }
  return {{"elements", elements}, {"element_factors", factors}};
}

json condition_json(const SupportCondition& c) {
  if (c.kind == SupportCondition::Kind::spring) return c.stiffness;
  return to_string(c);
}

json damage_value(const BeamSpec& spec) {
  json out = json::array();
  if (spec.damage.empty() && spec.mass_damage.empty() && spec.stiffness_profile.empty() &&
      spec.mass_profile.empty() && spec.support_damage.empty())
    return out;
  const BeamStructure beam(spec);  // the mesh the factors apply to
  const auto ranges = [&](const std::vector<DamageRange>& list, const char* kind,
                          const char* factor_name) {
    for (const DamageRange& d : list) {
      json entry = {{"kind", kind}, {"x_m", {d.x_begin, d.x_end}}, {factor_name, d.stiffness_factor}};
      entry.update(element_factors(beam, {d}, {}));
      out.push_back(entry);
    }
  };
  ranges(spec.damage, "stiffness", "stiffness_factor");
  ranges(spec.mass_damage, "mass", "mass_factor");
  for (const auto& [profile, kind] : {std::pair{&spec.stiffness_profile, "stiffness_profile"},
                                      std::pair{&spec.mass_profile, "mass_profile"}}) {
    if (profile->empty()) continue;
    json entry = {{"kind", kind}, {"file", profile->source}};
    entry.update(element_factors(beam, {}, *profile));
    out.push_back(entry);
  }
  BeamSpec healthy = spec;
  healthy.support_damage.clear();
  const std::vector<Support> before = healthy.effective_supports();
  for (const SupportDamage& d : spec.support_damage) {
    const Support& s = before[d.support - 1];
    const SupportCondition& c = d.rotational ? s.rotational : s.vertical;
    out.push_back({{"kind", "support"},
                   {"support", d.support},
                   {"x_m", s.x},
                   {"direction", d.rotational ? "rotational" : "vertical"},
                   {"factor", d.factor},
                   {"stiffness_before", c.stiffness},
                   {"stiffness_after", c.stiffness * d.factor}});
  }
  return out;
}

json supports_value(const BeamStructure& beam) {
  json out = json::array();
  for (const Support& s : beam.supports())
    out.push_back({{"x_m", s.x},
                   {"vertical", condition_json(s.vertical)},
                   {"rotational", condition_json(s.rotational)}});
  return out;
}

}  // namespace

std::string damage_json(const BeamSpec& spec) { return damage_value(spec).dump(); }

std::string run_manifest_json(const Config& config, const Bridge& bridge,
                              const CrossingResult& result, double wall_time_s,
                              const BandPowerReport& band_powers,
                              const std::vector<ColumnExtremes>& extremes,
                              const Scenario* scenario) {
  nlohmann::ordered_json j;
  j["program"] = "vbi";
  j["version"] = version_string;
  nlohmann::ordered_json keys;
  for (const auto& [key, value] : resolved_keys(config)) keys[key] = value;
  j["config"] = keys;
  std::vector<double> f;
  for (double w : bridge.circular_frequencies()) f.push_back(w / (2 * M_PI));
  j["bridge"] = {{"n_dofs", bridge.n_dofs()},
                 {"frequencies_hz", f},
                 {"rayleigh_alpha_per_s", bridge.rayleigh().alpha},
                 {"rayleigh_beta_s", bridge.rayleigh().beta}};
  j["bridge"]["supports"] = supports_value(bridge.beam());
  j["bridge"]["damage"] = damage_value(bridge.beam().spec());
  if (scenario != nullptr && scenario->motion.profile) {
    const VehicleMotion& m = scenario->motion;
    const double length = scenario->beam.total_length();
    j["motion"] = {{"speed_profile", m.profile->source()},
                   {"speed_at_start_m_s", m.profile->speed_at(m.start)},
                   {"speed_at_entry_m_s", m.profile->speed_at(0.0)},
                   {"speed_at_exit_m_s", m.profile->speed_at(length)},
                   {"entry_time_s", m.profile->travel_time(m.start, 0.0)},
                   {"exit_time_s", m.profile->travel_time(m.start, length)}};
  }
  if (const VehicleSpec* spec = scenario != nullptr ? vehicle_of(*scenario) : nullptr) {
    // The vehicle as assembled: its DOFs (after any hinge), rigid-ground frequencies, axles.
    const Vehicle vehicle(*spec);
    std::vector<std::string> dofs;
    for (Index i = 0; i < vehicle.n_dofs(); ++i) dofs.push_back(vehicle.describe_dof(i));
    std::vector<std::string> coordinates;
    for (const VehicleCoordinate& c : vehicle.coordinates()) coordinates.push_back(c.name);
    j["vehicle"] = {{"n_bodies", vehicle.n_bodies()},
                    {"dofs", dofs},
                    {"coordinates", coordinates},
                    {"rigid_ground_frequencies_hz", vehicle.rigid_ground_frequencies_hz()},
                    {"axle_distances_behind_front_m", axle_distances_behind_front(*spec)}};
  }
  if (scenario != nullptr && !scenario->traffic.empty()) {
    // Every vehicle (vehicle 1 first): where and when it starts, how it drives, when it is on
    // the bridge (traffic.hpp).
    nlohmann::ordered_json vehicles = nlohmann::ordered_json::array();
    const double length = scenario->beam.total_length();
    for (int k = 0; k < n_vehicles(*scenario); ++k) {
      const VehicleMotion& m = motion_of(*scenario, k);
      const double vehicle_length = load_length(load_of(*scenario, k));
      nlohmann::ordered_json v;
      v["vehicle"] = k + 1;
      v["kind"] = vehicle_of(*scenario) ? "vehicle" : "moving_force";
      v["n_axles"] = axle_distances_behind_front(load_of(*scenario, k)).size();
      v["direction"] = m.direction == Direction::forward ? "forward" : "backward";
      v["start_m"] = m.start;
      v["start_time_s"] = m.start_time;
      v["speed_m_s"] = m.speed;
      v["acceleration_m_s2"] = m.acceleration;
      v["entry_time_s"] = member_entry_time(m, vehicle_length, length);
      v["exit_time_s"] = member_exit_time(m, vehicle_length, length);
      vehicles.push_back(v);
    }
    j["traffic"] = vehicles;
  }
  if (!result.static_axle_loads.empty()) j["static_axle_loads_n"] = result.static_axle_loads;
  j["n_steps"] = result.n_steps;
  j["end_time_s"] = result.end_time;
  j["n_bridge_factorizations"] = result.counters.n_factorizations;
  j["n_vehicle_only_solves"] = result.counters.n_vehicle_only_solves;
  j["n_approach_steps"] = result.n_approach_steps;
  nlohmann::ordered_json stats = nlohmann::ordered_json::object();
  for (const auto& s : result.integrator_statistics) stats[s.name] = s.value;
  j["integrator_statistics"] = stats;
  if (!band_powers.values.empty()) {
    nlohmann::ordered_json bp;
    bp["f_low_hz"] = band_powers.f_low_hz;
    bp["f_high_hz"] = band_powers.f_high_hz;
    for (const auto& [name, value] : band_powers.values) bp[name] = value;
    j["psd_band_power"] = bp;
  }
  nlohmann::ordered_json amplification = nlohmann::ordered_json::object();
  for (const ColumnExtremes& e : extremes)
    if (!std::isnan(e.dynamic_amplification)) amplification[e.column] = e.dynamic_amplification;
  if (!amplification.empty()) j["dynamic_amplification"] = amplification;
  j["wall_time_s"] = wall_time_s;
  return j.dump(2) + "\n";
}

}  // namespace vbi
