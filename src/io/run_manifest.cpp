#include "vbi/io/run_manifest.hpp"

#include <nlohmann/json.hpp>

#include "vbi/core/version.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi {

namespace {
nlohmann::ordered_json damage_value(const BeamSpec& spec) {
  nlohmann::ordered_json ranges = nlohmann::ordered_json::array();
  for (const DamageRange& d : spec.damage)
    ranges.push_back({{"x_m", {d.x_begin, d.x_end}},
                      {"stiffness_factor", d.stiffness_factor},
                      {"elements", damaged_elements(spec, d)}});
  return ranges;
}
}  // namespace

std::string damage_json(const BeamSpec& spec) { return damage_value(spec).dump(); }

std::string run_manifest_json(const Config& config, const Bridge& bridge,
                              const CrossingResult& result, double wall_time_s,
                              const BandPowerReport& band_powers) {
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
  j["bridge"]["damage"] = damage_value(bridge.beam().spec());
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
  j["wall_time_s"] = wall_time_s;
  return j.dump(2) + "\n";
}

}  // namespace vbi
