// Road features (road_features.hpp): the closed-form patch averages against a quadrature of the
// point profile, continuity in a feature's position, and the features on every road source.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/core/error.hpp"
#include "vbi/road/road_keys.hpp"
#include "vbi/road/road_spec.hpp"

using namespace vbi;
using vbi::test::input_error_message;

namespace {

RoadFeature feature(RoadFeatureKind kind, double x, double length, double height) {
  RoadFeature f;
  f.kind = kind;
  f.x = x;
  f.length = length;
  f.height = height;
  return f;
}

/// The patch average by the midpoint rule on `n` cells of the point values (independent of the
/// antiderivatives the code uses).
double quadrature_average(const std::vector<RoadFeature>& features, double x, double width,
                          int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    sum += feature_elevation(features, x - 0.5 * width + (i + 0.5) * width / n, 0.0);
  return sum / n;
}

}  // namespace

TEST_CASE("road features: closed-form patch averages equal a quadrature of the point profile",
          "[road]") {
  const std::vector<std::vector<RoadFeature>> cases{
      {feature(RoadFeatureKind::step, 2.0, 0.0, 0.01)},
      {feature(RoadFeatureKind::ramp, 2.0, 1.5, -0.02)},
      {feature(RoadFeatureKind::bump, 2.0, 0.5, 0.03)},
      {feature(RoadFeatureKind::pothole, 2.0, 0.4, -0.05)},
      {feature(RoadFeatureKind::gap, 2.0, 0.08, -0.02)},
      {feature(RoadFeatureKind::step, 2.0, 0.0, 0.01), feature(RoadFeatureKind::bump, 2.1, 0.3, 0.02)}};
  const int n = 20000;
  for (const auto& features : cases) {
    // The midpoint rule misses at most half a cell at each jump of a step or gap: Σ|jump| / 2n
    // of the average; on the continuous shapes at most (width / n)^2 max|r''| / 24, below 1e-9 m
    // here (the pothole's r'' = 2 pi^2 depth / length^2 = 6.2 1/m at width 1 m).
    double jumps = 0.0;
    for (const RoadFeature& f : features)
      if (f.kind == RoadFeatureKind::step || f.kind == RoadFeatureKind::gap)
        jumps += (f.kind == RoadFeatureKind::gap ? 2.0 : 1.0) * std::abs(f.height);
    const double margin = jumps * 0.5 / n + 1e-9;
    for (double width : {0.05, 0.24, 1.0})
      for (double x = 1.0; x <= 4.5; x += 0.0173)
        CHECK(feature_elevation(features, x, width) ==
              Approx(quadrature_average(features, x, width, n)).margin(margin));
  }
}

TEST_CASE("road features: a step averaged over the patch is a ramp the patch long", "[road]") {
  const std::vector<RoadFeature> step{feature(RoadFeatureKind::step, 3.0, 0.0, 0.01)};
  CHECK(feature_elevation(step, 3.0 - 0.12, 0.24) == 0.0);
  CHECK(feature_elevation(step, 3.0, 0.24) == Approx(0.005).epsilon(1e-12));
  CHECK(feature_elevation(step, 3.06, 0.24) == Approx(0.0075).epsilon(1e-12));
  CHECK(feature_elevation(step, 3.0 + 0.12, 0.24) == Approx(0.01).epsilon(1e-12));
  CHECK(feature_elevation(step, 50.0, 0.24) == Approx(0.01).epsilon(1e-12));  // it stays
  // A cosine bump and a gap return to zero; a ramp stays at its height.
  CHECK(feature_elevation({feature(RoadFeatureKind::bump, 3.0, 0.5, 0.02)}, 4.0, 0.24) ==
        Approx(0.0).margin(1e-15));
  CHECK(feature_elevation({feature(RoadFeatureKind::ramp, 3.0, 2.0, 0.02)}, 9.0, 0.24) ==
        Approx(0.02).epsilon(1e-12));
}

TEST_CASE("road features: the sampled road is continuous in a feature's position", "[road]") {
  // Moving a step by 1e-9 m moves the road under the wheel by at most 1e-9 m x its slope
  // (h / patch), wherever the step falls between two samples.
  const SampledProfile flat(0.0, 0.01, std::vector<double>(1001, 0.0));
  for (double x_step : {3.0, 3.005, 3.0099999}) {
    for (double patch : {0.0, 0.24}) {
      const SampledProfile a =
          with_features(flat, {feature(RoadFeatureKind::step, x_step, 0.0, 0.01)}, patch);
      const SampledProfile b =
          with_features(flat, {feature(RoadFeatureKind::step, x_step + 1e-9, 0.0, 0.01)}, patch);
      double change = 0.0;
      for (std::size_t i = 0; i < a.n_samples(); ++i)
        change = std::max(change, std::abs(a.elevations()[i] - b.elevations()[i]));
      CHECK(change <= 1e-9 * 0.01 / std::max(patch, 0.01) * (1 + 1e-6));
      CHECK(change > 0.0);
    }
  }
}

TEST_CASE("road features: added to a smooth, an ISO 8608 and a measured road", "[road]") {
  RoadSpec smooth;
  smooth.footprint = 0.24;
  smooth.features = {feature(RoadFeatureKind::bump, 5.0, 0.5, 0.02)};
  const auto with_bump = make_road_profile(smooth, 0.0, 10.0);
  CHECK(with_bump->elevation(5.25) == Approx(feature_elevation(smooth.features, 5.25, 0.24)));
  CHECK(with_bump->elevation(2.0) == 0.0);

  RoadSpec iso;
  Iso8608RoadSource source;
  source.iso.psd_level = 16e-6;
  iso.source = source;
  iso.footprint = 0.24;
  const auto rough = make_road_profile(iso, 0.0, 10.0);
  iso.features = smooth.features;
  const auto rough_with_bump = make_road_profile(iso, 0.0, 10.0);
  for (double x = 0.0; x <= 10.0; x += 0.01)
    CHECK(rough_with_bump->elevation(x) - rough->elevation(x) ==
          Approx(feature_elevation(iso.features, x, 0.24)).margin(1e-12));

  RoadSpec measured;
  measured.source = MeasuredRoadSource{
      std::make_shared<const MeasuredProfile>(MeasuredProfile{"m", {-5.0, 20.0}, {0.0, 0.0}}),
      0.01};
  measured.features = {feature(RoadFeatureKind::gap, 3.0, 0.05, -0.02)};
  CHECK(make_road_profile(measured, 0.0, 10.0)->elevation(3.025) ==
        Approx(-0.02).epsilon(1e-9));  // point contact: averaged over one sample spacing
}

TEST_CASE("road features: road.features as written, and its refusals", "[road][parameters]") {
  RoadKeys keys;
  ParameterList list;
  declare_road_keys(list, keys);
  list.set("road.features", "step:0:0.01, ramp:8.333:12.5:0.01, bump:20:0.5:0.02, "
                            "pothole:22:0.4:0.03, gap:15:0.05:0.02");
  REQUIRE(keys.features.size() == 5);
  CHECK(keys.features[1].kind == RoadFeatureKind::ramp);
  CHECK(keys.features[1].length == Approx(12.5 - 8.333));
  CHECK(keys.features[3].height == -0.03);  // a pothole's depth, downwards
  CHECK(to_road_spec(keys).features == keys.features);
  const std::vector<std::pair<std::string, std::string>> texts = list.values();
  for (const auto& [key, text] : texts)
    if (key == "road.features")
      CHECK(text == "step:0:0.01,ramp:8.333:12.5:0.01,bump:20:0.5:0.02,pothole:22:0.4:0.03,"
                    "gap:15:0.05:0.02");
  list.set("road.features", "none");
  CHECK(keys.features.empty());
  for (const char* bad : {"step:1", "ramp:5:4:0.01", "pothole:3:0.4:-0.01", "hump:3:1:0.1",
                          "bump:3:0:0.01", "bump:3:0.5:2", "step:0x1:0.01"}) {
    const std::string message = input_error_message([&] { list.set("road.features", bad); });
    INFO(bad << ": " << message);
    CHECK(message.find("road.features") != std::string::npos);
  }
}
