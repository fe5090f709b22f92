// The traffic keys (traffic_keys.hpp).
#include "vbi/io/traffic_keys.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/vehicle/vehicle_keys.hpp"

namespace vbi {

void declare_traffic_keys(ParameterList& l, TrafficKeys& traffic) {
  const std::string per_vehicle =
      " (one value for every further vehicle, or one per vehicle; vehicle 1 is vehicle.*)";
  l.add("traffic.models", traffic.models,
        "further vehicles on the road at the same time, e.g. half_car,half_car: all vehicles or, "
        "with vehicle.model = moving_force, all moving_force (default vehicle.model; a model "
        "equal to vehicle.model is vehicle 1's vehicle with its vehicle.* changes, another is its "
        "preset)" +
            per_vehicle,
        vehicle_model_names());
  l.add("traffic.forces", traffic.forces, "N",
        "moving forces only: each further force, downward (default vehicle.force)" + per_vehicle);
  l.add("traffic.speeds", traffic.speeds, "m/s",
        "speed of each further vehicle at its start (default vehicle.speed)" + per_vehicle,
        Range::positive());
  l.add("traffic.starts", traffic.starts, "m",
        "front-axle position of each further vehicle at t = 0 (default: a convoy at "
        "traffic.headway; backward vehicles from L - vehicle.start on)" +
            per_vehicle);
  l.add("traffic.start_times", traffic.start_times, "s",
        "time each further vehicle starts from its start position, standing there until then "
        "(default 0)" +
            per_vehicle,
        Range::non_negative());
  l.add("traffic.directions", traffic.directions,
        "forward (left to right, as vehicle 1) or backward (right to left: its front axle "
        "leads towards x = 0)" +
            per_vehicle,
        {"forward", "backward"});
  l.add("traffic.accelerations", traffic.accelerations, "m/s^2",
        "constant acceleration of each further vehicle from its start (default 0; negative = "
        "braking)" +
            per_vehicle);
  l.add("traffic.headway", traffic.headway, "m",
        "without traffic.starts: front-axle to front-axle distance of a convoy; forward vehicle "
        "k + 1 starts k headways behind vehicle.start, the m-th backward one at "
        "L - vehicle.start + (m - 1) headways",
        Range::positive(), "");
  l.declare(
      {"traffic.count", "", "all", "integer >= 0, at most the number listed",
       "how many of the listed further vehicles are present (the first ones): 0 = vehicle 1 "
       "alone; without any list, that many copies of the defaults"},
      [&traffic](const std::string& text) {
        const std::string t = trim(text);
        if (t == "all") {
          traffic.count.reset();
          return;
        }
        long n = 0;
        try {
          n = parse_integer("traffic.count", t);
        } catch (const InputError&) {
          throw InputError("traffic.count", text, "must be all or an integer >= 0");
        }
        if (n < 0 || n > 1000)
          throw InputError("traffic.count", text,
                           "must be all or an integer 0 .. 1000 (further vehicles)");
        traffic.count = n;
      },
      [&traffic] { return traffic.count ? std::to_string(*traffic.count) : std::string("all"); },
      {[&traffic](double n) {
         if (n != std::floor(n) || n < 0 || n > 1000)
           throw InputError("traffic.count", format_number(n),
                            "must be all or an integer 0 .. 1000 (further vehicles)");
         traffic.count = static_cast<long>(n);
       },
       [&traffic]() -> std::optional<double> {
         if (!traffic.count) return std::nullopt;
         return static_cast<double>(*traffic.count);
       }});
}

}  // namespace vbi
