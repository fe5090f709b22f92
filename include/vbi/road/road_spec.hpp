#pragma once
/// \file
/// Where the road under the wheels comes from, as a typed alternative, and the profile it
/// describes over a given path.

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "vbi/road/iso8608.hpp"
#include "vbi/road/measured_profile.hpp"
#include "vbi/road/road_features.hpp"
#include "vbi/road/road_profile.hpp"

namespace vbi {

/// r(x) = 0 everywhere.
struct SmoothRoadSource {};

/// One ISO 8608 realisation; iso.x_begin and iso.x_end are set from the vehicle's path.
struct Iso8608RoadSource {
  Iso8608Spec iso;
};

/// A measured profile (read by road/road_file), resampled onto a grid of spacing dx.
struct MeasuredRoadSource {
  std::shared_ptr<const MeasuredProfile> profile;
  double dx = 0.01;  ///< resampling step [m]
};

using RoadSource = std::variant<SmoothRoadSource, Iso8608RoadSource, MeasuredRoadSource>;

struct RoadSpec {
  RoadSource source;       ///< default: smooth
  double footprint = 0.0;  ///< tyre-patch moving-average length [m] (0: point contact)
  /// Local features added to the source's profile, averaged over the footprint.
  std::vector<RoadFeature> features;
  /// The sample spacing of the features on a smooth road [m] (an ISO 8608 or measured road
  /// samples them on its own grid).
  double feature_dx = 0.01;
};

/// The name of the source kind: smooth, iso8608, file.
const char* road_source_name(const RoadSource& source);

/// The road under every wheel over [x_begin, x_end] [m] (all wheels share one track; the rear
/// sees the front's profile delayed by the spacing). Throws SpecError(road_file) for a measured
/// profile that does not cover the range.
std::unique_ptr<RoadProfile> make_road_profile(const RoadSpec& spec, double x_begin, double x_end);

}  // namespace vbi
