// Road features in closed form (road_features.hpp): each feature's elevation r(s) has an
// antiderivative R(s) = ∫_{-inf}^{s} r, so its average over a tyre patch [x - b/2, x + b/2] is
// (R(x + b/2) - R(x - b/2)) / b, exact for any patch and position.
#include "vbi/road/road_features.hpp"

#include <algorithm>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"

namespace vbi {

namespace {

constexpr double pi = 3.14159265358979323846;

/// r(s) of one feature [m].
double elevation_at(const RoadFeature& f, double s) {
  const double u = s - f.x;  // [m] from its start
  switch (f.kind) {
    case RoadFeatureKind::step:
      return u >= 0.0 ? f.height : 0.0;
    case RoadFeatureKind::ramp:
      return f.height * std::clamp(u / f.length, 0.0, 1.0);
    case RoadFeatureKind::bump:
    case RoadFeatureKind::pothole:
      if (u <= 0.0 || u >= f.length) return 0.0;
      return 0.5 * f.height * (1.0 - std::cos(2.0 * pi * u / f.length));
    case RoadFeatureKind::gap:
      return u >= 0.0 && u <= f.length ? f.height : 0.0;
  }
  return 0.0;
}

/// R(s) = ∫_{-inf}^{s} r of one feature [m^2].
double integral_to(const RoadFeature& f, double s) {
  const double u = s - f.x;
  if (u <= 0.0) return 0.0;
  switch (f.kind) {
    case RoadFeatureKind::step:
      return f.height * u;
    case RoadFeatureKind::ramp:
      return u <= f.length ? 0.5 * f.height * u * u / f.length
                           : f.height * (0.5 * f.length + (u - f.length));
    case RoadFeatureKind::bump:
    case RoadFeatureKind::pothole: {
      const double w = std::min(u, f.length);
      return 0.5 * f.height * (w - f.length / (2.0 * pi) * std::sin(2.0 * pi * w / f.length));
    }
    case RoadFeatureKind::gap:
      return f.height * std::min(u, f.length);
  }
  return 0.0;
}

}  // namespace

const char* to_string(RoadFeatureKind kind) {
  switch (kind) {
    case RoadFeatureKind::step:
      return "step";
    case RoadFeatureKind::ramp:
      return "ramp";
    case RoadFeatureKind::bump:
      return "bump";
    case RoadFeatureKind::pothole:
      return "pothole";
    case RoadFeatureKind::gap:
      return "gap";
  }
  return "";
}

double feature_elevation(const std::vector<RoadFeature>& features, double x, double width) {
  double r = 0.0;
  for (const RoadFeature& f : features)
    r += width > 0.0 ? (integral_to(f, x + 0.5 * width) - integral_to(f, x - 0.5 * width)) / width
                     : elevation_at(f, x);
  return r;
}

SampledProfile with_features(const SampledProfile& profile,
                             const std::vector<RoadFeature>& features, double width) {
  std::vector<double> r = profile.elevations();
  const double patch = std::max(width, profile.dx());
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] += feature_elevation(features, profile.x_begin() + static_cast<double>(i) * profile.dx(),
                              patch);
  return SampledProfile(profile.x_begin(), profile.dx(), std::move(r));
}

void validate(const std::vector<RoadFeature>& features) {
  for (const RoadFeature& f : features) {
    const std::string text = std::string(to_string(f.kind)) + " at " + format_number(f.x) + " m";
    if (!std::isfinite(f.x) || !std::isfinite(f.length) || !std::isfinite(f.height))
      throw SpecError("road.features", text, "the feature's values must be finite");
    if (f.kind != RoadFeatureKind::step && !(f.length > 0.0))
      throw SpecError("road.features", text, "its length must be > 0 [m]");
    if ((f.kind == RoadFeatureKind::pothole || f.kind == RoadFeatureKind::gap) &&
        !(f.height < 0.0))
      throw SpecError("road.features", text, "its depth must be > 0 [m]");
    if (std::abs(f.height) > 1.0)
      throw SpecError("road.features", text,
                      "its height must be at most 1 m (a road feature, not terrain)");
  }
}

}  // namespace vbi
