// The road keys (road_keys.hpp) and the RoadSpec they make.
#include "vbi/road/road_keys.hpp"

#include <memory>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/road/road_file.hpp"

namespace vbi {

std::vector<std::string> road_class_names() { return {"A", "B", "C", "D", "E", "F", "G", "H"}; }

void declare_road_keys(ParameterList& l, RoadKeys& road) {
  l.add_choice("road.profile", road.profile, "smooth, iso8608 or file",
               {"smooth", "iso8608", "file"});
  l.add_choice("road.class", road.road_class,
               "ISO 8608 class (geometric-mean G_d(n0) of the class unless road.psd_level is set)",
               road_class_names());
  l.add("road.psd_level", road.psd_level, "m^3", "G_d(n0 = 0.1 cycles/m), overrides the class",
        Range::positive(), "");
  l.add("road.seed", road.iso.seed, "", "random seed of the profile (std::mt19937_64)",
        Range::non_negative());
  l.add("road.n_min", road.iso.n_min, "cycles/m", "lowest spatial frequency of the ISO profile",
        Range::positive());
  l.add("road.n_max", road.iso.n_max, "cycles/m", "highest spatial frequency of the ISO profile",
        Range::positive());
  l.add("road.dx", road.iso.dx, "m", "sample spacing of the generated or resampled profile",
        Range::positive());
  l.add_file("road.file", road.file,
             "CSV with header x_m,elevation_m, x in bridge coordinates, linear interpolation");
  l.add("road.footprint", road.footprint, "m", "tyre-patch moving-average length (0.24 is usual)",
        Range::non_negative());
}

RoadSpec to_road_spec(const RoadKeys& keys) {
  RoadSpec road;
  road.footprint = keys.footprint;
  if (!(keys.iso.n_min < keys.iso.n_max))
    throw InputError("road.n_min", format_number(keys.iso.n_min),
                     "needs 0 < road.n_min < road.n_max [cycles/m]");
  if (keys.profile == "iso8608") {
    Iso8608RoadSource iso{keys.iso};
    iso.iso.psd_level =
        keys.psd_level ? *keys.psd_level : iso8608_class_level(keys.road_class.front());
    road.source = iso;
  } else if (keys.profile == "file") {
    if (keys.file.empty())
      throw InputError("road.file", "",
                       "road.profile = file needs road.file (CSV x_m,elevation_m)");
    try {
      road.source = MeasuredRoadSource{
          std::make_shared<const MeasuredProfile>(read_road_file(keys.file)), keys.iso.dx};
    } catch (const XyFileError& e) {
      throw InputError("road.file", keys.file, e.what());
    }
  }
  return road;
}

}  // namespace vbi
