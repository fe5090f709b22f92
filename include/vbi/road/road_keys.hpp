#pragma once
/// \file
/// The road keys (road.*: docs/interface.md), declared beside the values they set, and the
/// RoadSpec they make. A road of class, level and seed is a choice of words and numbers the
/// RoadSpec's variant cannot hold before all of them are read, so they are kept here first.

#include <optional>
#include <string>
#include <vector>

#include "vbi/core/parameter_list.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/road/road_spec.hpp"

namespace vbi {

struct RoadKeys {
  std::string profile = road_source_name(RoadSpec{}.source);  ///< smooth, iso8608 or file
  std::string road_class = "A";             ///< ISO 8608 class A .. H (its geometric-mean level)
  std::optional<double> psd_level;          ///< G_d(n0) [m^3]; overrides the class
  Iso8608Spec iso;                          ///< seed, n_min, n_max [cycles/m], dx [m]
  std::string file;                         ///< profile = file: CSV x_m,elevation_m
  double footprint = RoadSpec{}.footprint;  ///< tyre-patch averaging length [m]
  std::vector<RoadFeature> features;        ///< steps, ramps, bumps, potholes, gaps
};

/// The ISO 8608 classes of road.class, A .. H.
std::vector<std::string> road_class_names();

/// Binds the road keys to `road`.
void declare_road_keys(ParameterList& list, RoadKeys& road);

/// The road of `road` (a measured profile is read from its file). Throws InputError naming the
/// key.
RoadSpec to_road_spec(const RoadKeys& road);

}  // namespace vbi
