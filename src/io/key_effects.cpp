// Where a key has an effect (parameters.hpp, key_without_effect): the keys each one is about,
// the keys that decide it, and why it has none in a configuration. A study refuses an axis,
// condition or draw over a key that provably does nothing in any of its cells.
#include <algorithm>
#include <functional>

#include "vbi/core/number_format.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi {

namespace {

/// How the road of `p` reads in a message: "a smooth road (road.profile = smooth)".
std::string road_text(const RunParameters& p) {
  const std::string kind = p.road_profile == "smooth" ? "a smooth road"
                           : p.road_profile == "file" ? "a measured road"
                                                      : "an ISO 8608 road";
  return kind + " (road.profile = " + p.road_profile + ")";
}

/// The further vehicles present (to_traffic's count, without its checks).
std::size_t n_further_vehicles(const RunParameters& p) {
  if (!p.further_vehicles.empty())
    return p.traffic_count ? static_cast<std::size_t>(*p.traffic_count)
                           : p.further_vehicles.size();
  std::size_t n = 0;
  for (std::size_t size :
       {p.traffic_models.size(), p.traffic_forces.size(), p.traffic_speeds.size(),
        p.traffic_starts.size(), p.traffic_start_times.size(), p.traffic_directions.size(),
        p.traffic_accelerations.size()})
    n = std::max(n, size);
  return p.traffic_count ? static_cast<std::size_t>(*p.traffic_count) : n;
}

/// Where a key has an effect: the keys it is about, the keys that decide it, and why it has
/// none in a configuration (empty: it has one). Only what is provably a no-op is listed: the
/// generator's keys on a road that is not generated, the file's on a road that is not read,
/// the further vehicles' without further vehicles, a moving force's load on a vehicle.
struct KeyScope {
  std::vector<const char*> keys;
  std::vector<const char*> decided_by;
  std::function<std::string(const RunParameters&)> without_effect;
};

const std::vector<KeyScope>& key_scopes() {
  static const std::vector<KeyScope> scopes{
      {{"road.psd_level", "road.seed", "road.n_min", "road.n_max"},
       {"road.profile"},
       [](const RunParameters& p) {
         return p.road_profile == "iso8608"
                    ? std::string()
                    : "has no effect on " + road_text(p) + "; set road.profile = iso8608";
       }},
      {{"road.class"},
       {"road.profile", "road.psd_level"},
       [](const RunParameters& p) {
         if (p.road_profile != "iso8608")
           return "has no effect on " + road_text(p) + "; set road.profile = iso8608";
         if (p.road_psd_level)
           return std::string("has no effect: road.psd_level = ") +
                  format_number(*p.road_psd_level) + " fixes the level; remove road.psd_level";
         return std::string();
       }},
      {{"road.dx", "road.footprint"},
       {"road.profile"},
       [](const RunParameters& p) {
         return p.road_profile != "smooth"
                    ? std::string()
                    : "has no effect on " + road_text(p) + "; set road.profile" +
                          " = iso8608 or file";
       }},
      {{"road.file"},
       {"road.profile"},
       [](const RunParameters& p) {
         return p.road_profile == "file"
                    ? std::string()
                    : "has no effect on " + road_text(p) + "; set road.profile = file";
       }},
      {{"traffic.models", "traffic.forces", "traffic.speeds", "traffic.starts",
        "traffic.start_times", "traffic.directions", "traffic.accelerations",
        "traffic.headway"},
       {"traffic.count", "traffic.models", "traffic.forces", "traffic.speeds",
        "traffic.starts", "traffic.start_times", "traffic.directions",
        "traffic.accelerations"},
       [](const RunParameters& p) {
         if (n_further_vehicles(p) == 0)
           return std::string("has no effect without further vehicles (") + "traffic.count" +
                  " = 0); set traffic.count >= 1";
         return std::string();
       }},
      {{"vehicle.force"},
       {"vehicle.model"},
       [](const RunParameters& p) {
         return p.vehicle_model == "moving_force"
                    ? std::string()
                    : std::string("has no effect on a vehicle (") + "vehicle.model = " +
                          p.vehicle_model + "): it is the load of vehicle.model" +
                          " = moving_force";
       }},
  };
  return scopes;
}

const KeyScope* scope_of(const std::string& k) {
  for (const KeyScope& s : key_scopes())
    for (const char* covered : s.keys)
      if (k == covered) return &s;
  return nullptr;
}

}  // namespace

std::string key_without_effect(const std::string& k, const RunParameters& p) {
  const KeyScope* s = scope_of(k);
  if (s == nullptr) return {};
  std::string why = s->without_effect(p);
  // traffic.headway: a convoy's spacing, unused where the starts are given.
  if (why.empty() && k == "traffic.headway" && !p.traffic_starts.empty())
    why = std::string("has no effect where ") + "traffic.starts" +
          " places the further vehicles; remove traffic.starts";
  return why;
}

std::vector<std::string> keys_deciding_effect(const std::string& k) {
  std::vector<std::string> out;
  if (const KeyScope* s = scope_of(k)) out.assign(s->decided_by.begin(), s->decided_by.end());
  if (k == "traffic.headway") out.push_back("traffic.starts");
  return out;
}

}  // namespace vbi
