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
std::string road_text(const RunSpec& p) {
  const std::string kind = p.road.profile == "smooth" ? "a smooth road"
                           : p.road.profile == "file" ? "a measured road"
                                                      : "an ISO 8608 road";
  return kind + " (road.profile = " + p.road.profile + ")";
}

/// The further vehicles present (to_traffic's count, without its checks).
std::size_t n_further_vehicles(const RunSpec& p) {
  if (!p.further_vehicles.empty())
    return p.traffic.count ? static_cast<std::size_t>(*p.traffic.count)
                           : p.further_vehicles.size();
  std::size_t n = 0;
  for (std::size_t size :
       {p.traffic.models.size(), p.traffic.forces.size(), p.traffic.speeds.size(),
        p.traffic.starts.size(), p.traffic.start_times.size(), p.traffic.directions.size(),
        p.traffic.accelerations.size()})
    n = std::max(n, size);
  return p.traffic.count ? static_cast<std::size_t>(*p.traffic.count) : n;
}

/// Where a key has an effect: the keys it is about, the keys that decide it, and why it has
/// none in a configuration (empty: it has one). Only what is provably a no-op is listed: the
/// generator's keys on a road that is not generated, the file's on a road that is not read,
/// the further vehicles' without further vehicles, a moving force's load on a vehicle.
struct KeyScope {
  std::vector<const char*> keys;
  std::vector<const char*> decided_by;
  std::function<std::string(const RunSpec&)> without_effect;
};

const std::vector<KeyScope>& key_scopes() {
  static const std::vector<KeyScope> scopes{
      {{"road.psd_level", "road.seed", "road.n_min", "road.n_max"},
       {"road.profile"},
       [](const RunSpec& p) {
         return p.road.profile == "iso8608"
                    ? std::string()
                    : "has no effect on " + road_text(p) + "; set road.profile = iso8608";
       }},
      {{"road.class"},
       {"road.profile", "road.psd_level"},
       [](const RunSpec& p) {
         if (p.road.profile != "iso8608")
           return "has no effect on " + road_text(p) + "; set road.profile = iso8608";
         if (p.road.psd_level)
           return std::string("has no effect: road.psd_level = ") +
                  format_number(*p.road.psd_level) + " fixes the level; remove road.psd_level";
         return std::string();
       }},
      {{"road.dx", "road.footprint"},
       {"road.profile", "road.features"},
       [](const RunSpec& p) {
         return p.road.profile != "smooth" || !p.road.features.empty()
                    ? std::string()
                    : "has no effect on " + road_text(p) + " without road.features; set " +
                          "road.profile = iso8608 or file, or give road.features";
       }},
      {{"road.file"},
       {"road.profile"},
       [](const RunSpec& p) {
         return p.road.profile == "file"
                    ? std::string()
                    : "has no effect on " + road_text(p) + "; set road.profile = file";
       }},
      {{"traffic.models", "traffic.forces", "traffic.speeds", "traffic.starts",
        "traffic.start_times", "traffic.directions", "traffic.accelerations",
        "traffic.headway"},
       {"traffic.count", "traffic.models", "traffic.forces", "traffic.speeds",
        "traffic.starts", "traffic.start_times", "traffic.directions",
        "traffic.accelerations"},
       [](const RunSpec& p) {
         if (n_further_vehicles(p) == 0)
           return std::string("has no effect without further vehicles (") + "traffic.count" +
                  " = 0); set traffic.count >= 1";
         return std::string();
       }},
      {{"vehicle.force"},
       {"vehicle.model"},
       [](const RunSpec& p) {
         return p.vehicle.model == "moving_force"
                    ? std::string()
                    : std::string("has no effect on a vehicle (") + "vehicle.model = " +
                          p.vehicle.model + "): it is the load of vehicle.model" +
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

std::string key_without_effect(const std::string& k, const RunSpec& p) {
  const KeyScope* s = scope_of(k);
  if (s == nullptr) return {};
  std::string why = s->without_effect(p);
  // traffic.headway: a convoy's spacing, unused where the starts are given.
  if (why.empty() && k == "traffic.headway" && !p.traffic.starts.empty())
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
