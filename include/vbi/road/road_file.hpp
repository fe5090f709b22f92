#pragma once
/// \file
/// Measured road profiles (road.file): the two-column CSV `x_m,elevation_m` of core/xy_file.hpp,
/// x in bridge coordinates [m], the elevation [m]. docs/interface.md, road.file.

#include <string>

#include "vbi/core/xy_file.hpp"
#include "vbi/road/measured_profile.hpp"

namespace vbi {

/// Reads the whole file. Throws XyFileError.
MeasuredProfile read_road_file(const std::string& path);

}  // namespace vbi
