#pragma once
/// \file
/// The traffic keys: the further vehicles as lists (traffic.models, traffic.speeds, ..., one
/// entry per vehicle: the shorthand of the [vehicle.N] sections, translated into them by
/// io/parameters.hpp's further_vehicles), the convoy's headway and how many are present.

#include <optional>
#include <string>
#include <vector>

#include "vbi/core/parameter_list.hpp"

namespace vbi {

struct TrafficKeys {
  /// One entry per further vehicle (one value = every vehicle); empty = the defaults.
  std::vector<std::string> models;      ///< empty = vehicle.model for each
  std::vector<double> forces;           ///< [N]
  std::vector<double> speeds;           ///< [m/s]
  std::vector<double> starts;           ///< [m]
  std::vector<double> start_times;      ///< [s]
  std::vector<double> accelerations;    ///< [m/s^2]
  std::vector<std::string> directions;  ///< forward | backward
  std::optional<double> headway;        ///< [m], front axle to front axle
  std::optional<long> count;            ///< of the further vehicles; unset = all
  /// Whether any list is given.
  bool any_list() const {
    return !models.empty() || !forces.empty() || !speeds.empty() || !starts.empty() ||
           !start_times.empty() || !directions.empty() || !accelerations.empty();
  }
};

/// Binds the traffic.* keys to `traffic`.
void declare_traffic_keys(ParameterList& list, TrafficKeys& traffic);

}  // namespace vbi
