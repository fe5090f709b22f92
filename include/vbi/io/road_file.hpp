#pragma once
/// \file
/// Two-column CSV data files: measured road profiles (the header `x_m,elevation_m`, then one
/// `x,elevation` pair a line [m, m]) and factor profiles of the bridge (`x_m,factor`). x may be
/// non-uniform but must increase strictly; blank lines are skipped; a UTF-8 byte-order mark is
/// accepted; a missing or non-numeric value is an error naming its line. docs/interface.md,
/// road.file, bridge.stiffness_profile.

#include <stdexcept>
#include <string>
#include <vector>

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

/// The columns of a file with the header `x_name,y_name`. Throws RoadFileError (the message says
/// which line and why).
struct XyData {
  std::vector<double> x, y;
};
XyData read_xy_file(const std::string& path, const std::string& x_name, const std::string& y_name);

}  // namespace vbi
