#pragma once
/// \file
/// A measured road profile: elevation samples at increasing (possibly non-uniform) positions, as
/// read from a file by road/road_file, and its resampling onto the uniform grid the time loop uses.

#include <string>
#include <vector>

#include "vbi/road/road_profile.hpp"

namespace vbi {

struct MeasuredProfile {
  std::string source;             ///< where the data came from (a file name), for messages
  std::vector<double> x;          ///< positions in bridge coordinates [m], strictly increasing
  std::vector<double> elevation;  ///< r(x) [m], one per position
};

/// The profile resampled by linear interpolation onto the uniform grid from x_begin to x_end with
/// m = ceil((x_end - x_begin)/dx) intervals, i.e. the spacing (x_end - x_begin)/m, which is dx
/// itself when dx divides the range and slightly less otherwise: the result then ends exactly at
/// x_end and never needs data beyond the measurement. Throws SpecError(road_file) when the data do
/// not cover [x_begin, x_end] (the vehicle's path), PreconditionError for dx <= 0 or an empty or
/// non-finite range.
SampledProfile resample(const MeasuredProfile& profile, double x_begin, double x_end, double dx);

}  // namespace vbi
