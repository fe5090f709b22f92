#include "vbi/road/road_spec.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

void validate(const RoadSpec& spec) {
  if (spec.profile != "smooth" && spec.profile != "iso8608" && spec.profile != "file")
    throw InputError("road.profile", spec.profile, "must be smooth, iso8608 or file");
  if (!(spec.footprint >= 0.0))
    throw InputError("road.footprint", format_number(spec.footprint), "must be >= 0 [m]");
  if (spec.profile == "file" && spec.file.empty())
    throw InputError("road.file", "", "road.profile = file needs road.file (CSV x_m,elevation_m)");
}

std::unique_ptr<RoadProfile> make_road_profile(const RoadSpec& spec, double x_begin, double x_end) {
  validate(spec);
  if (spec.profile == "smooth") return std::make_unique<SmoothRoad>();
  // Pad by half the footprint so the moving average is full-width over the path.
  const double pad = 0.5 * spec.footprint + 2 * spec.iso.dx;
  SampledProfile raw = [&] {
    if (spec.profile == "file")
      return read_profile_file(spec.file, x_begin - pad, x_end + pad, spec.iso.dx);
    Iso8608Spec iso = spec.iso;
    iso.x_begin = x_begin - pad;
    iso.x_end = x_end + pad;
    return make_iso8608_profile(iso);
  }();
  if (spec.footprint > 0.0)
    return std::make_unique<SampledProfile>(moving_average(raw, spec.footprint));
  return std::make_unique<SampledProfile>(std::move(raw));
}

}  // namespace vbi
