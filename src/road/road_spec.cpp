#include "vbi/road/road_spec.hpp"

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
  if (std::holds_alternative<SmoothRoadSource>(spec.source)) return std::make_unique<SmoothRoad>();
  const auto sample = [&](double dx) {
    // Pad by half the footprint so the moving average is full-width over the path.
    const double pad = 0.5 * spec.footprint + 2 * dx;
    if (const auto* measured = std::get_if<MeasuredRoadSource>(&spec.source)) {
      if (!measured->profile) throw PreconditionError("make_road_profile", "", "no measured data");
      return resample(*measured->profile, x_begin - pad, x_end + pad, dx);
    }
    Iso8608Spec iso = std::get<Iso8608RoadSource>(spec.source).iso;
    iso.x_begin = x_begin - pad;
    iso.x_end = x_end + pad;
    return make_iso8608_profile(iso);
  };
  const double dx = std::holds_alternative<MeasuredRoadSource>(spec.source)
                        ? std::get<MeasuredRoadSource>(spec.source).dx
                        : std::get<Iso8608RoadSource>(spec.source).iso.dx;
  SampledProfile raw = sample(dx);
  if (spec.footprint > 0.0)
    return std::make_unique<SampledProfile>(moving_average(raw, spec.footprint));
  return std::make_unique<SampledProfile>(std::move(raw));
}

}  // namespace vbi
