// The keys of the bridge's own sensors (sensor_keys.hpp), declared beside SensorLayout.
#include "vbi/recording/sensor_keys.hpp"

#include <algorithm>
#include <cctype>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"

namespace vbi {

namespace {

/// The quantities of a comma list of suffixes, each once, in the order given.
std::vector<SensorQuantity> parse_quantities(const std::string& text) {
  std::vector<SensorQuantity> out;
  for (const std::string& item : split_list("output.sensor_quantities", text)) {
    const auto* found =
        std::find_if(std::begin(all_sensor_quantities), std::end(all_sensor_quantities),
                     [&](SensorQuantity q) { return item == suffix(q); });
    if (found == std::end(all_sensor_quantities)) {
      std::vector<std::string> names;
      for (SensorQuantity q : all_sensor_quantities) names.push_back(suffix(q));
      throw InputError("output.sensor_quantities", item,
                       "each item must be one of " + join(names, ", "));
    }
    if (std::find(out.begin(), out.end(), *found) == out.end()) out.push_back(*found);
  }
  return out;
}

}  // namespace

void declare_sensor_keys(ParameterList& l, SensorLayout& layout) {
  l.declare(
      {"output.sensors", "m", "",
       "x or name:x,... with 0 <= x <= L; a name is a letter then letters, digits or _",
       "deck sensors anywhere: columns <name>_<quantity> (default names sensor1, sensor2, ...)"},
      [&layout](const std::string& text) {
        std::vector<BridgeSensor> sensors;
        const std::string items = trim(text) == "none" ? std::string() : text;
        for (const std::string& item : split_list("output.sensors", items)) {
          const std::size_t colon = item.rfind(':');
          BridgeSensor sensor;
          sensor.name = colon == std::string::npos ? "sensor" + std::to_string(sensors.size() + 1)
                                                   : trim(item.substr(0, colon));
          const std::optional<double> x =
              as_number(trim(colon == std::string::npos ? item : item.substr(colon + 1)));
          if (!x)
            throw InputError("output.sensors", item,
                             "each sensor is x or name:x with x a number [m]");
          sensor.x = *x;
          const bool name_ok = !sensor.name.empty() &&
                               std::isalpha(static_cast<unsigned char>(sensor.name[0])) &&
                               std::all_of(sensor.name.begin(), sensor.name.end(), [](char c) {
                                 return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                               });
          if (!name_ok)
            throw InputError("output.sensors", item,
                             "a sensor name is a letter followed by letters, digits or _");
          for (const char* reserved :
               {"bridge_", "body", "axle", "contact", "road", "deck_under", "x_front"})
            if (sensor.name.rfind(reserved, 0) == 0)
              throw InputError("output.sensors", item,
                               std::string("a sensor name must not start with '") + reserved +
                                   "' (the name of other history columns)");
          for (const BridgeSensor& s : sensors)
            if (s.name == sensor.name)
              throw InputError("output.sensors", item,
                               "two sensors are named '" + sensor.name + "'");
          sensors.push_back(sensor);
        }
        layout.sensors = std::move(sensors);
      },
      [&layout] {
        std::string out;
        for (const BridgeSensor& s : layout.sensors)
          out += (out.empty() ? "" : ",") + s.name + ":" + format_number(s.x);
        return out;
      });
  {
    std::vector<std::string> names;
    for (SensorQuantity q : all_sensor_quantities) names.push_back(suffix(q));
    l.declare(
        {"output.sensor_quantities", "", "", "comma list of " + join(names, " | "),
         "what each sensor records: disp, vel, acc, rot, curv, strain (needs "
         "output.fibre_distance), moment, shear"},
        [&layout](const std::string& text) { layout.quantities = parse_quantities(text); },
        [&layout] {
          std::vector<std::string> out;
          for (SensorQuantity q : layout.quantities) out.push_back(suffix(q));
          return join(out, ",");
        });
  }
  l.add("output.fibre_distance", layout.fibre_distance, "m",
        "distance of the strain fibre below the neutral axis (bottom fibre: positive; strain = "
        "distance x curvature, tension positive)");
  l.add("output.under_wheels", layout.under_wheels,
        "true: also record the deck deflection and bending moment under each wheel "
        "(deck_under<i>_disp, deck_under<i>_moment)");
  l.declare(
      {"output.vehicle_dofs", "", "", "standard | all",
       "standard: each body's bounce _disp and _acc, its pitch _acc, each axle's _disp and _acc; "
       "all: _disp, _vel and _acc of every body bounce and pitch and every axle"},
      [&layout](const std::string& text) {
        const std::string t = trim(text);
        if (t != "standard" && t != "all")
          throw InputError("output.vehicle_dofs", text, "must be one of standard, all");
        layout.all_vehicle_dofs = t == "all";
      },
      [&layout] { return std::string(layout.all_vehicle_dofs ? "all" : "standard"); });
  l.add("output.static_response", layout.static_response,
        "true: beside every sensor and under-wheel column of a quasi-static quantity, its static "
        "response to the same loads at the same positions (<column>_static); extremes.csv gives "
        "the dynamic amplification");
}

}  // namespace vbi
