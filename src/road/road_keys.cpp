// The road keys (road_keys.hpp) and the RoadSpec they make.
#include "vbi/road/road_keys.hpp"

#include <memory>
#include <optional>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/road/road_file.hpp"

namespace vbi {

namespace {

/// The text of road.features: kind:x:... per feature (parse_features reads it).
std::string features_text(const std::vector<RoadFeature>& features) {
  std::string out;
  for (const RoadFeature& f : features) {
    std::vector<double> values{f.x};
    if (f.kind == RoadFeatureKind::ramp)
      values.insert(values.end(), {f.x + f.length, f.height});
    else if (f.kind == RoadFeatureKind::step)
      values.push_back(f.height);
    else if (f.kind == RoadFeatureKind::bump)
      values.insert(values.end(), {f.length, f.height});
    else
      values.insert(values.end(), {f.length, -f.height});
    out += (out.empty() ? "" : ",") + std::string(to_string(f.kind)) + ":" +
           join_numbers(values, ":");
  }
  return out;
}

constexpr const char* features_allowed =
    "none, or a comma list of step:x:height, ramp:x0:x1:height, bump:x:length:height, "
    "pothole:x:length:depth, gap:x:width:depth (x in bridge coordinates [m], heights [m], "
    "x0 < x1, lengths and depths > 0)";

std::vector<RoadFeature> parse_features(const std::string& text) {
  std::vector<RoadFeature> features;
  const std::string items = trim(text) == "none" ? std::string() : text;
  for (const std::string& item : split_list("road.features", items)) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    for (std::size_t colon = item.find(':'); ; colon = item.find(':', begin)) {
      parts.push_back(trim(item.substr(begin, colon == std::string::npos ? std::string::npos
                                                                          : colon - begin)));
      if (colon == std::string::npos) break;
      begin = colon + 1;
    }
    const std::string& kind = parts.front();
    std::vector<double> v;
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const std::optional<double> x = as_finite_number(parts[i]);
      if (!x) throw InputError("road.features", item, features_allowed);
      v.push_back(*x);
    }
    RoadFeature f;
    f.x = v.empty() ? 0.0 : v[0];
    if (kind == "step" && v.size() == 2) {
      f.kind = RoadFeatureKind::step;
      f.height = v[1];
    } else if (kind == "ramp" && v.size() == 3) {
      f.kind = RoadFeatureKind::ramp;
      f.length = v[1] - v[0];
      f.height = v[2];
    } else if ((kind == "bump" || kind == "pothole" || kind == "gap") && v.size() == 3) {
      f.kind = kind == "bump" ? RoadFeatureKind::bump
               : kind == "pothole" ? RoadFeatureKind::pothole
                                   : RoadFeatureKind::gap;
      f.length = v[1];
      f.height = kind == "bump" ? v[2] : -v[2];
      if (kind != "bump" && !(v[2] > 0.0))
        throw InputError("road.features", item, "a " + kind + "'s depth must be > 0 [m]");
    } else {
      throw InputError("road.features", item, features_allowed);
    }
    if (f.kind != RoadFeatureKind::step && !(f.length > 0.0))
      throw InputError("road.features", item,
                       f.kind == RoadFeatureKind::ramp ? "a ramp needs x0 < x1 [m]"
                                                       : "its length must be > 0 [m]");
    try {
      validate(std::vector<RoadFeature>{f});
    } catch (const SpecError& e) {
      throw InputError("road.features", item, e.allowed());
    }
    features.push_back(f);
  }
  return features;
}

}  // namespace

std::vector<std::string> road_class_names() { return {"A", "B", "C", "D", "E", "F", "G", "H"}; }

void declare_road_keys(ParameterList& l, RoadKeys& road) {
  l.add_choice("road.profile", road.profile, "smooth, iso8608 or file",
               {"smooth", "iso8608", "file"});
  l.add_choice("road.class", road.road_class,
               "ISO 8608 class (geometric-mean G_d(n0) of the class unless road.psd_level is set)",
               road_class_names());
  l.add("road.psd_level", road.psd_level, "m^3",
        "G_d(n0 = 0.1 cycles/m), overrides the class (class H: 0.262 m^3)", {0.0, 1.0, true},
        "");
  l.add("road.seed", road.iso.seed, "", "random seed of the profile (std::mt19937_64)",
        Range::non_negative());
  l.add("road.n_min", road.iso.n_min, "cycles/m", "lowest spatial frequency of the ISO profile",
        Range::positive());
  l.add("road.n_max", road.iso.n_max, "cycles/m", "highest spatial frequency of the ISO profile",
        Range::positive());
  l.add("road.dx", road.iso.dx, "m", "sample spacing of the generated or resampled profile (and of road.features on a "
        "smooth road)",
        Range::positive());
  l.add_file("road.file", road.file,
             "CSV with header x_m,elevation_m, x in bridge coordinates, linear interpolation");
  l.add("road.footprint", road.footprint, "m", "tyre-patch moving-average length (0.24 is usual)",
        {0.0, 10.0});
  l.declare({"road.features", "m", "", features_allowed,
             "local features added to the profile (any road.profile), each averaged over "
             "road.footprint in closed form: a step (an expansion joint), a ramp that rises and "
             "stays, a cosine bump or pothole, a gap with sharp edges"},
            [&road](const std::string& text) { road.features = parse_features(text); },
            [&road] { return features_text(road.features); });
}

RoadSpec to_road_spec(const RoadKeys& keys) {
  RoadSpec road;
  road.footprint = keys.footprint;
  road.features = keys.features;
  road.feature_dx = keys.iso.dx;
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
