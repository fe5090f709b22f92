#include "vbi/road/road_profile.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "vbi/core/error.hpp"

namespace vbi {

SampledProfile::SampledProfile(double x_begin, double dx, std::vector<double> elevations)
    : x_begin_(x_begin), dx_(dx), elevations_(std::move(elevations)) {
  if (!std::isfinite(x_begin_)) {
    throw PreconditionError("SampledProfile", format_number(x_begin_),
                            "the profile's first x must be finite [m]");
  }
  if (!(dx_ > 0.0) || !std::isfinite(dx_)) {
    throw PreconditionError("SampledProfile", format_number(dx_),
                            "the profile's sample spacing must be > 0 [m]");
  }
  if (elevations_.size() < 2) {
    throw PreconditionError("SampledProfile", std::to_string(elevations_.size()) + " samples",
                            "a sampled profile needs at least 2 samples");
  }
  for (std::size_t i = 0; i < elevations_.size(); ++i) {
    if (!std::isfinite(elevations_[i])) {
      throw PreconditionError("SampledProfile", format_number(elevations_[i]),
                              "every elevation must be finite (sample " + std::to_string(i) + ")");
    }
  }
  for (const double r : elevations_) amplitude_ = std::max(amplitude_, std::abs(r));
}

double SampledProfile::x_end() const {
  return x_begin_ + static_cast<double>(elevations_.size() - 1) * dx_;
}

void SampledProfile::locate(double x, std::size_t& i, double& t) const {
  const std::size_t n_intervals = elevations_.size() - 1;
  double s = (x - x_begin_) / dx_;
  // The tolerance absorbs the rounding of an x_end the caller computed differently; NaN fails both
  // comparisons and is reported too.
  constexpr double tolerance = 1e-6;
  if (!(s >= -tolerance && s <= static_cast<double>(n_intervals) + tolerance)) {
    throw PreconditionError("SampledProfile", format_number(x),
                            "x = " + format_number(x) +
                                " m is outside the road profile, which covers [" +
                                format_number(x_begin_) + ", " + format_number(x_end()) + "] m");
  }
  if (s < 0.0) s = 0.0;
  // s >= 0: truncation is the floor (and stays inline, unlike std::floor without SSE4.1).
  i = std::min(static_cast<std::size_t>(s), n_intervals - 1);
  t = s - static_cast<double>(i);
  if (t > 1.0) t = 1.0;
}

double SampledProfile::elevation(double x) const {
  std::size_t i = 0;
  double t = 0.0;
  locate(x, i, t);
  return elevations_[i] + t * (elevations_[i + 1] - elevations_[i]);
}

double SampledProfile::slope(double x) const {
  std::size_t i = 0;
  double t = 0.0;
  locate(x, i, t);
  // The slope at sample j is the backward difference d_j = (r_j - r_{j-1}) / dx (d_0 = d_1), and
  // between samples it is interpolated linearly, as VBI-2D does: continuous in x, so that the tyre
  // damper's rate v r'(x) does not jump when rounding puts a wheel on one side of a sample or the
  // other (the interpolant's own slope, constant on each interval, jumps at every sample, which a
  // wheel whose v t_n lands on the grid meets at every step).
  const auto backward = [&](std::size_t j) {
    const std::size_t k = j == 0 ? 1 : j;
    return (elevations_[k] - elevations_[k - 1]) / dx_;
  };
  return (1.0 - t) * backward(i) + t * backward(i + 1);
}

}  // namespace vbi
