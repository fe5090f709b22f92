#include "vbi/road/road_profile.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/core/error.hpp"

namespace {

using vbi::test::input_error_key;
using vbi::test::input_error_message;
using vbi::test::throws_precondition_error;

}  // namespace

TEST_CASE("SmoothRoad is zero everywhere", "[road]") {
  const vbi::SmoothRoad road;
  const vbi::RoadProfile& r = road;
  for (const double x : {-100.0, 0.0, 3.5, 1e6}) {
    CHECK(r.elevation(x) == 0.0);
    CHECK(r.slope(x) == 0.0);
  }
}

TEST_CASE("SampledProfile interpolates linearly and reports its grid", "[road]") {
  // r = 0.002 x^2 sampled at x = -1, -0.5, ..., 2: between samples the interpolant is the chord.
  std::vector<double> r;
  for (int i = 0; i <= 6; ++i) {
    const double x = -1.0 + 0.5 * i;
    r.push_back(0.002 * x * x);
  }
  const vbi::SampledProfile p(-1.0, 0.5, r);
  CHECK(p.x_begin() == -1.0);
  CHECK(p.x_end() == 2.0);
  CHECK(p.dx() == 0.5);
  CHECK(p.n_samples() == 7);
  CHECK(p.elevations() == r);

  // At the samples: exact.
  CHECK(p.elevation(-1.0) == r[0]);
  CHECK(p.elevation(0.5) == Approx(r[3]).margin(1e-18));
  CHECK(p.elevation(2.0) == r[6]);
  // Between: the chord value and the chord slope.
  const double x = 0.8;  // in [0.5, 1.0]
  const double chord = r[3] + (x - 0.5) / 0.5 * (r[4] - r[3]);
  CHECK(p.elevation(x) == Approx(chord).epsilon(1e-14));
  // The slope: the backward differences d_i = (r_i - r_{i-1}) / dx at the samples, linear
  // between them, continuous in x (within rounding of a sample, either side gives d_i).
  const double d3 = (r[3] - r[2]) / 0.5, d4 = (r[4] - r[3]) / 0.5;
  CHECK(p.slope(x) == Approx(d3 + (x - 0.5) / 0.5 * (d4 - d3)).epsilon(1e-12));
  CHECK(p.slope(0.5) == Approx(d3).epsilon(1e-12));
  CHECK(p.slope(std::nextafter(0.5, 1.0)) == Approx(d3).epsilon(1e-12));
  CHECK(p.slope(std::nextafter(0.5, 0.0)) == Approx(d3).epsilon(1e-12));
  CHECK(p.slope(0.5 + 1e-9) - p.slope(0.5) == Approx(1e-9 / 0.5 * (d4 - d3)).margin(1e-15));
  CHECK(p.slope(-1.0) == Approx((r[1] - r[0]) / 0.5).epsilon(1e-12));
  CHECK(p.slope(2.0) == Approx((r[6] - r[5]) / 0.5).epsilon(1e-12));
}

TEST_CASE("SampledProfile is exact for a linear road and O(1) anywhere on it", "[road]") {
  std::vector<double> r(100001);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = 0.01 + 0.003 * (static_cast<double>(i) * 0.01);
  const vbi::SampledProfile p(0.0, 0.01, r);
  for (const double x : {0.0, 0.005, 123.456, 999.999, 1000.0}) {
    CHECK(p.elevation(x) == Approx(0.01 + 0.003 * x).epsilon(1e-12));
    CHECK(p.slope(x) == Approx(0.003).epsilon(1e-9));
  }
}

TEST_CASE("SampledProfile refuses queries outside its range, naming x and the range", "[road]") {
  const vbi::SampledProfile p(-2.0, 0.25, std::vector<double>(9, 0.001));  // covers [-2, 0]
  REQUIRE(p.x_end() == 0.0);
  CHECK(throws_precondition_error([&] { p.elevation(-2.1); }));
  CHECK(throws_precondition_error([&] { p.elevation(0.01); }));
  CHECK(throws_precondition_error([&] { p.slope(0.3); }));
  CHECK(throws_precondition_error([&] { p.elevation(std::numeric_limits<double>::quiet_NaN()); }));
  try {
    p.elevation(5.0);
    FAIL("no exception");
  } catch (const vbi::PreconditionError& e) {
    const std::string what = e.what();
    CHECK(what.find("x = 5 m") != std::string::npos);
    CHECK(what.find("[-2, 0] m") != std::string::npos);
  }
  // Rounding-level overshoot at the ends is clamped, not refused.
  CHECK(p.elevation(0.0 + 1e-12) == 0.001);
  CHECK(p.elevation(-2.0 - 1e-12) == 0.001);
}

TEST_CASE("SampledProfile validates its samples", "[road]") {
  CHECK(throws_precondition_error([] { vbi::SampledProfile(0.0, 0.0, {0.0, 0.0}); }));
  CHECK(throws_precondition_error([] { vbi::SampledProfile(0.0, -0.1, {0.0, 0.0}); }));
  CHECK(throws_precondition_error([] { vbi::SampledProfile(0.0, 0.1, {0.0}); }));
  CHECK(throws_precondition_error([] {
    vbi::SampledProfile(0.0, 0.1, {0.0, std::numeric_limits<double>::infinity()});
  }));
  CHECK(throws_precondition_error([] {
    vbi::SampledProfile(std::numeric_limits<double>::quiet_NaN(), 0.1, {0.0, 0.0});
  }));
}
