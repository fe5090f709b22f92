#include "vbi/road/road_spec.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/core/overloaded.hpp"

namespace vbi {

const char* road_source_name(const RoadSource& source) {
  return std::visit(Overloaded{[](const SmoothRoadSource&) { return "smooth"; },
                               [](const Iso8608RoadSource&) { return "iso8608"; },
                               [](const MeasuredRoadSource&) { return "file"; }},
                    source);
}

std::unique_ptr<RoadProfile> make_road_profile(const RoadSpec& spec, double x_begin, double x_end) {
  validate(spec.features);
  const bool smooth = std::holds_alternative<SmoothRoadSource>(spec.source);
  if (smooth && spec.features.empty()) return std::make_unique<SmoothRoad>();
  const auto sample = [&](double dx) {
    // Pad by half the footprint so the moving average is full-width over the path.
    const double pad = 0.5 * spec.footprint + 2 * dx;
    if (smooth) {
      const auto n = static_cast<std::size_t>(std::ceil((x_end - x_begin + 2 * pad) / dx)) + 1;
      return SampledProfile(x_begin - pad, dx, std::vector<double>(n, 0.0));
    }
    if (const auto* measured = std::get_if<MeasuredRoadSource>(&spec.source)) {
      if (!measured->profile) throw PreconditionError("make_road_profile", "", "no measured data");
      return resample(*measured->profile, x_begin - pad, x_end + pad, dx);
    }
    Iso8608Spec iso = std::get<Iso8608RoadSource>(spec.source).iso;
    iso.x_begin = x_begin - pad;
    iso.x_end = x_end + pad;
    return make_iso8608_profile(iso);
  };
  const double dx = smooth ? spec.feature_dx
                 : std::holds_alternative<MeasuredRoadSource>(spec.source)
                     ? std::get<MeasuredRoadSource>(spec.source).dx
                     : std::get<Iso8608RoadSource>(spec.source).iso.dx;
  SampledProfile raw = sample(dx);
  if (spec.footprint > 0.0 && !smooth) raw = moving_average(raw, spec.footprint);
  if (spec.features.empty()) return std::make_unique<SampledProfile>(std::move(raw));
  return std::make_unique<SampledProfile>(with_features(raw, spec.features, spec.footprint));
}

}  // namespace vbi
