#include "vbi/road/measured_profile.hpp"

#include <algorithm>
#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

SampledProfile resample(const MeasuredProfile& profile, double x_begin, double x_end, double dx) {
  if (!std::isfinite(dx) || !(dx > 0.0))
    throw PreconditionError("resample", format_number(dx), "the sample spacing must be > 0 [m]");
  if (!std::isfinite(x_begin) || !std::isfinite(x_end) || !(x_end > x_begin))
    throw PreconditionError("resample", format_number(x_begin) + ", " + format_number(x_end),
                            "the range must be finite and end after it begins [m]");
  const std::vector<double>& xs = profile.x;
  const std::vector<double>& rs = profile.elevation;
  if (xs.size() != rs.size())
    throw PreconditionError("resample", profile.source, "one elevation per position");
  const double tolerance = 1e-9 * (1.0 + std::max(std::abs(x_begin), std::abs(x_end)));  // [m]
  if (xs.size() < 2 || xs.front() > x_begin + tolerance || xs.back() < x_end - tolerance) {
    const std::string covered =
        xs.empty() ? std::string("no data")
                   : "[" + format_number(xs.front()) + ", " + format_number(xs.back()) + "] m";
    throw SpecError("road.file", profile.source,
                    "the profile covers " + covered + ", but the run needs [" +
                        format_number(x_begin) + ", " + format_number(x_end) + "] m");
  }
  const double span = x_end - x_begin;
  // Samples x_begin + i dx whose last one reaches x_end; the tolerance keeps a range that is a
  // multiple of dx from getting an extra sample through rounding.
  const double intervals = std::ceil(span / dx - 1e-9);
  // As many samples as an ISO 8608 period may hold (2^26, 512 MiB): road.dx = 1e-9 m over a
  // crossing's road asked for 10^10 of them (bad_alloc).
  constexpr double max_samples = 67108864.0;
  if (!(intervals + 1.0 <= max_samples))
    throw SpecError("road.dx", format_number(dx),
                    "the measured road resampled over the run's " + format_number(span) +
                        " m would need " + format_number(intervals + 1.0) +
                        " samples; at most 67108864 (road.dx >= " +
                        format_number(span / (max_samples - 1.0)) + " m)");
  const std::size_t n_intervals = static_cast<std::size_t>(intervals);
  const double grid_dx = span / static_cast<double>(n_intervals);
  std::vector<double> resampled(n_intervals + 1);
  std::size_t j = 0;  // data interval [xs[j], xs[j+1]] holding the current grid point
  for (std::size_t i = 0; i <= n_intervals; ++i) {
    const double x = i == n_intervals ? x_end : x_begin + static_cast<double>(i) * grid_dx;
    while (j + 2 < xs.size() && xs[j + 1] < x) ++j;
    // Clamping handles the grid ends lying within `tolerance` outside the data.
    const double t = std::clamp((x - xs[j]) / (xs[j + 1] - xs[j]), 0.0, 1.0);
    resampled[i] = rs[j] + t * (rs[j + 1] - rs[j]);
  }
  return SampledProfile(x_begin, grid_dx, std::move(resampled));
}

}  // namespace vbi
