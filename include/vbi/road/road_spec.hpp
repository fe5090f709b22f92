#pragma once
/// \file
/// The `road.*` keys as a typed spec, and the profile they describe over a given path.

#include <memory>
#include <string>

#include "vbi/road/iso8608.hpp"
#include "vbi/road/road_profile.hpp"

namespace vbi {

struct RoadSpec {
  std::string profile = "smooth";  ///< smooth, iso8608, file
  Iso8608Spec iso;                 ///< psd_level, band, seed, dx (x range set by the path)
  std::string file;                ///< CSV x_m,elevation_m (profile = file)
  double footprint = 0.0;          ///< tyre-patch moving-average length [m]
};

/// Throws InputError naming the `road.*` key.
void validate(const RoadSpec& spec);

/// The road under every wheel over [x_begin, x_end] [m] (all wheels share one track; the rear
/// sees the front's profile delayed by the spacing).
std::unique_ptr<RoadProfile> make_road_profile(const RoadSpec& spec, double x_begin, double x_end);

}  // namespace vbi
