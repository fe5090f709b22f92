// Every key of vbi, in one table: each module declares the keys of its own specs beside them
// (structure/beam_keys, vehicle/vehicle_keys, road/road_keys, time/solver_keys,
// recording/sensor_keys, analysis/psd_keys, analysis/study_keys; io's bridge table, traffic and
// ensemble keys), and RunSpec composes them in help order. Where else a key is spelt (an error, a
// check), tests/io/key_literals_test.cpp checks that it is declared.
#include <algorithm>
#include <cctype>

#include "vbi/analysis/psd_keys.hpp"
#include "vbi/analysis/study_keys.hpp"
#include "vbi/io/ensemble_keys.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/traffic_keys.hpp"
#include "vbi/recording/sensor_keys.hpp"
#include "vbi/road/road_keys.hpp"
#include "vbi/structure/beam_keys.hpp"
#include "vbi/time/solver_keys.hpp"
#include "vbi/vehicle/vehicle_keys.hpp"

namespace vbi {

bool is_open_study_key(const std::string& k) {
  // The open study sections: `<prefix><key or signal>`, the key or signal of the user's choosing.
  for (const char* prefix :
       {"study.axis.", "study.draw.", "study.scatter.", "study.noise.", "study.noise_density."}) {
    const std::string pre(prefix);
    if (k.size() > pre.size() && k.compare(0, pre.size(), pre) == 0) return true;
  }
  return false;
}

void declare_parameters(ParameterList& list, RunSpec& p) {
  declare_bridge_table_keys(list, p.bridge_table, p.beam);
  declare_beam_keys(list, p.beam, p.damping);
  declare_vehicle_keys(list, p.vehicle);
  declare_traffic_keys(list, p.traffic);
  for (std::size_t j = 0; j < p.further_vehicles.size(); ++j)
    declare_further_vehicle_keys(list, p.further_vehicles[j], std::to_string(j + 2));
  declare_road_keys(list, p.road);
  declare_solver_keys(list, p.solver);
  list.add("output.psd", p.output_psd,
           "signals whose PSD vbi run writes to psd.csv: history columns (e.g. axle1_acc, "
           "bridge_mid_acc) or axle_difference");
  declare_sensor_keys(list, p.sensors);
  declare_psd_keys(list, p.psd);
  declare_ensemble_keys(list, p.ensemble);
  declare_study_keys(list, p.study);
}

const std::vector<ParameterInfo>& parameter_infos() {
  static const std::vector<ParameterInfo> infos = [] {
    RunSpec defaults;
    ParameterList list;
    declare_parameters(list, defaults);
    // The keys of every further vehicle, once, as vehicle.<n>.* (numbered_vehicle_key).
    FurtherVehicleKeys further;
    const std::size_t first = list.infos().size();
    declare_further_vehicle_keys(list, further, "<n>");
    std::vector<ParameterInfo> out = list.infos();
    // Declared after traffic.*, shown after the vehicle.* keys.
    std::vector<ParameterInfo> numbered(out.begin() + static_cast<long>(first), out.end());
    out.resize(first);
    auto after_vehicle = std::find_if(out.begin(), out.end(), [](const ParameterInfo& i) {
      return i.key.rfind("traffic.", 0) == 0;
    });
    out.insert(after_vehicle, numbered.begin(), numbered.end());
    return out;
  }();
  return infos;
}

std::string further_vehicle_number(const std::string& key) {
  const std::string prefix = "vehicle.";
  if (key.rfind(prefix, 0) != 0) return "";
  std::size_t end = prefix.size();
  while (end < key.size() && std::isdigit(static_cast<unsigned char>(key[end]))) ++end;
  if (end == prefix.size() || end >= key.size() || key[end] != '.') return "";
  return key.substr(prefix.size(), end - prefix.size());
}

std::string numbered_vehicle_key(const std::string& key) {
  const std::string number = further_vehicle_number(key);
  if (number.empty()) return key;
  return "vehicle.<n>" + key.substr(std::string("vehicle.").size() + number.size());
}

const ParameterInfo* parameter_info(const std::string& key) {
  const std::string declared = numbered_vehicle_key(key);
  for (const ParameterInfo& info : parameter_infos())
    if (info.key == declared) return &info;
  return nullptr;
}

std::vector<std::string> bridge_keys() {
  RunSpec defaults;
  ParameterList list;
  declare_bridge_table_keys(list, defaults.bridge_table, defaults.beam);
  declare_beam_keys(list, defaults.beam, defaults.damping);
  std::vector<std::string> keys;
  for (const ParameterInfo& info : list.infos()) keys.push_back(info.key);
  return keys;
}

bool is_bridge_key(const std::string& key) {
  static const std::vector<std::string> keys = bridge_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::vector<std::string> declared_keys() {
  std::vector<std::string> keys;
  for (const ParameterInfo& info : parameter_infos()) keys.push_back(info.key);
  return keys;
}

}  // namespace vbi
