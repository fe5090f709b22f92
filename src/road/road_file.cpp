#include "vbi/road/road_file.hpp"

#include <utility>

namespace vbi {

MeasuredProfile read_road_file(const std::string& path) {
  XyData data = read_xy_file(path, "x_m", "elevation_m");
  return MeasuredProfile{path, std::move(data.x), std::move(data.y)};
}

}  // namespace vbi
