#pragma once
/// \file
/// Two-column CSV data files (a road profile `x_m,elevation_m`, a factor profile of the bridge
/// `x_m,factor`, a speed profile `x_m,speed_m_s`): the header, then one `x,y` pair a line. x may
/// be non-uniform but must increase strictly; blank lines are skipped; a UTF-8 byte-order mark is
/// accepted; a missing or non-numeric value is an error naming its line. Shared by the modules
/// whose keys name such a file (road, structure, vehicle), so it sits in core.

#include <stdexcept>
#include <string>
#include <vector>

namespace vbi {

/// What is wrong with a data file (missing, unreadable, not a regular file, or which line and
/// why). The key's declaration turns it into the one-line InputError naming the key.
class XyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The columns of a file with the header `x_name,y_name`. Throws XyFileError (the message says
/// which line and why).
struct XyData {
  std::vector<double> x, y;
};
XyData read_xy_file(const std::string& path, const std::string& x_name, const std::string& y_name);

}  // namespace vbi
