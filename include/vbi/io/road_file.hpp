#pragma once
/// \file
/// Measured road profiles from a CSV file: the header `x_m,elevation_m`, then one `x,elevation`
/// pair a line [m, m]; x may be non-uniform but must increase strictly; blank lines are skipped;
/// a UTF-8 byte-order mark is accepted. docs/interface.md, road.file.

#include <stdexcept>
#include <string>

#include "vbi/road/measured_profile.hpp"

namespace vbi {

/// What is wrong with a road file (missing, unreadable, or which line and why). The parameter
/// layer turns it into the one-line InputError naming the key.
class RoadFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the whole file. Throws RoadFileError.
MeasuredProfile read_road_file(const std::string& path);

}  // namespace vbi
