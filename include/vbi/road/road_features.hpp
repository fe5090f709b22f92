#pragma once
/// \file
/// Local road features added to any profile (smooth, ISO 8608, measured): a step (an expansion
/// joint's height difference), a ramp, a cosine bump, a pothole and a gap, at positions in bridge
/// coordinates. Each is averaged over the tyre patch in closed form (docs/theory.md §5.4), so that
/// the road under a wheel is continuous in the feature's position, size and the patch width: a
/// step becomes a ramp the patch's length long, as a tyre rolls onto it.

#include <string>
#include <vector>

#include "vbi/road/road_profile.hpp"

namespace vbi {

enum class RoadFeatureKind {
  step,     ///< r += height for x >= x (a joint's height difference; height < 0 steps down)
  ramp,     ///< r rises linearly by height over [x, x + length], and stays
  bump,     ///< r += height (1 - cos(2 pi (s - x) / length)) / 2 on [x, x + length]
  pothole,  ///< the bump's shape downwards: depth = -height > 0
  gap,      ///< r -= depth on [x, x + length] (sharp edges; a tyre patch longer bridges it)
};

struct RoadFeature {
  RoadFeatureKind kind = RoadFeatureKind::step;
  double x = 0.0;       ///< where it starts [m], bridge coordinates
  double length = 0.0;  ///< [m] > 0 (ramp, bump, pothole, gap); 0 for a step
  double height = 0.0;  ///< [m], upward positive (a pothole or gap: minus its depth)
  bool operator==(const RoadFeature& o) const {
    return kind == o.kind && x == o.x && length == o.length && height == o.height;
  }
};

/// The name of a kind as road.features spells it ("step", ...).
const char* to_string(RoadFeatureKind kind);

/// Σ of the features' elevations at x [m], each averaged over [x - width/2, x + width/2]
/// (width [m] >= 0; 0 = the point value).
double feature_elevation(const std::vector<RoadFeature>& features, double x, double width);

/// `profile` with the features added at its samples, each averaged over `width` [m] (the tyre
/// patch; at least the sample spacing, so that a feature between two samples still moves with
/// its position).
SampledProfile with_features(const SampledProfile& profile,
                             const std::vector<RoadFeature>& features, double width);

/// Throws SpecError("road.features", ...) for a feature of non-finite values, a length <= 0 where
/// one is needed, or a pothole or gap that rises.
void validate(const std::vector<RoadFeature>& features);

}  // namespace vbi
