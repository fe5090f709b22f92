// A speed profile v(x) (vehicle.speed_profile, docs/theory.md §0): the closed-form motion against
// a numerical integration of dx/dt = v(x); arrival times and positions inverse to each other; a
// table of one speed is the constant speed to rounding (motion and whole crossings); the coupled
// system at t equals the constant-speed system at the same place and speed; bad tables refused.
#include "vbi/vehicle/speed_profile.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "../support/same_motion.hpp"
#include "../support/vehicles.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/vehicle/vehicle_motion.hpp"

using namespace vbi;

namespace {

// Rows with a slowing, a constant and an accelerating segment; the vehicle starts before them.
const std::vector<double> rows_x{-5.0, 3.0, 10.0, 14.0, 20.0};
const std::vector<double> rows_v{25.0, 22.0, 15.0, 15.0, 19.0};

/// v(x) written out again from the table (linear interpolation, end values outside).
double table_speed(double x) {
  if (x <= rows_x.front()) return rows_v.front();
  if (x >= rows_x.back()) return rows_v.back();
  std::size_t k = 1;
  while (x > rows_x[k]) ++k;
  const double w = (x - rows_x[k - 1]) / (rows_x[k] - rows_x[k - 1]);
  return rows_v[k - 1] + w * (rows_v[k] - rows_v[k - 1]);
}

/// RK4 of dx/dt = v(x) from x0 over n steps of h: the positions at t = 0, h, 2h, ...
std::vector<double> rk4_path(double x0, double h, long n) {
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  x[0] = x0;
  for (long i = 0; i < n; ++i) {
    const double xi = x[static_cast<std::size_t>(i)];
    const double k1 = table_speed(xi), k2 = table_speed(xi + 0.5 * h * k1),
                 k3 = table_speed(xi + 0.5 * h * k2), k4 = table_speed(xi + h * k3);
    x[static_cast<std::size_t>(i) + 1] = xi + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

}  // namespace

TEST_CASE("speed profile: the closed form against RK4 of dx/dt = v(x)", "[vehicle]") {
  const SpeedProfile profile(rows_x, rows_v);
  const double x0 = -12.0, h = 1e-6;
  const long n = 2'000'000;  // 2 s: through every segment, out past the last row
  const std::vector<double> x = rk4_path(x0, h, n);
  double worst = 0.0, worst_speed = 0.0;
  for (long i = 0; i <= n; i += 1000) {
    const double t = static_cast<double>(i) * h, xi = x[static_cast<std::size_t>(i)];
    worst = std::max(worst, std::abs(profile.position(x0, t) - xi) / (xi - x0 + 1.0));
    worst_speed = std::max(worst_speed,
                           std::abs(profile.velocity(x0, t) - table_speed(xi)) / table_speed(xi));
  }
  INFO("max |x − x_RK4| / (distance + 1 m) " << worst << ", speed " << worst_speed);
  CHECK(x.back() > rows_x.back() + 5.0);
  CHECK(worst < 1e-10);
  CHECK(worst_speed < 1e-10);
  // The speed at a row and the acceleration g v, by a central difference of the velocity.
  CHECK(profile.speed_at(3.0) == 22.0);
  CHECK(profile.speed_at(-100.0) == 25.0);
  CHECK(profile.speed_at(100.0) == 19.0);
  CHECK(profile.speed_at(12.0) == 15.0);
  for (const double t : {0.1, 0.5, 0.9, 1.3}) {
    const double d = 1e-5;
    const double numerical = (profile.velocity(x0, t + d) - profile.velocity(x0, t - d)) / (2 * d);
    CHECK(profile.acceleration(x0, t) == Approx(numerical).epsilon(1e-6).margin(1e-9));
  }
}

TEST_CASE("speed profile: arrival times and positions are inverse to each other", "[vehicle]") {
  const SpeedProfile profile(rows_x, rows_v);
  for (const double x0 : {-12.0, -5.0, 0.0, 3.0, 12.5, 25.0}) {
    for (double t = -1.0; t <= 2.0; t += 0.0625) {
      const double x = profile.position(x0, t);
      CHECK(profile.travel_time(x0, x) == Approx(t).epsilon(1e-13).margin(1e-14));
      CHECK(profile.position(x0, profile.travel_time(x0, x)) == Approx(x).epsilon(1e-14));
    }
    // travel times add up, and VehicleMotion::time_at is the forward travel time
    CHECK(profile.travel_time(x0, 18.0) ==
          Approx(profile.travel_time(x0, 7.0) + profile.travel_time(7.0, 18.0)).epsilon(1e-14));
    const VehicleMotion motion{profile.speed_at(x0), x0, 0.0,
                               std::make_shared<const SpeedProfile>(rows_x, rows_v)};
    CHECK(motion.time_at(30.0) == profile.travel_time(x0, 30.0));
    CHECK(motion.time_at(x0 - 1.0) == 0.0);
    CHECK(std::isinf(motion.stop_time()));
    CHECK(motion.velocity(0.3) == profile.velocity(x0, 0.3));
    CHECK(motion.position(0.3) == profile.position(x0, 0.3));
    CHECK(motion.acceleration_at(0.3) == profile.acceleration(x0, 0.3));
  }
  // A single segment: x = x_k + v_k expm1(g τ)/g by hand (25 → 15 m/s over 15 m: g = −2/3 1/s).
  const SpeedProfile span({0.0, 15.0}, {25.0, 15.0});
  const double g = -10.0 / 15.0, t_exit = std::log(15.0 / 25.0) / g;
  CHECK(span.travel_time(0.0, 15.0) == Approx(t_exit).epsilon(1e-15));
  CHECK(span.position(0.0, 0.5) == Approx(25.0 * std::expm1(g * 0.5) / g).epsilon(1e-15));
  CHECK(span.velocity(0.0, 0.5) == Approx(25.0 * std::exp(g * 0.5)).epsilon(1e-15));
  CHECK(span.position(0.0, t_exit + 1.0) == Approx(15.0 + 15.0).epsilon(1e-14));
  CHECK(span.position(0.0, -1.0) == -25.0);
  // A nearly constant segment keeps full accuracy (log1p/expm1): 20 → 20 (1 + 1e-12) over 10 m.
  const SpeedProfile creeping({0.0, 10.0}, {20.0, 20.0 * (1.0 + 1e-12)});
  CHECK(creeping.travel_time(0.0, 10.0) == Approx(0.5 * (1.0 - 0.5e-12)).epsilon(1e-15));
}

TEST_CASE("speed profile: a table of one speed is the constant speed to rounding", "[vehicle]") {
  // The table's motion is its own code path (segment, base, advance), the constant speed is
  // x0 + v t: they agree to a few roundings of the larger term (a compiler may contract either
  // into an FMA), and a crossing's histories to rounding (the goldens' 1e-9 of each column's
  // largest |value|, tests/golden/README.md). The speed and acceleration are read, not computed.
  const auto two = std::make_shared<const SpeedProfile>(std::vector<double>{0.0, 10.0},
                                                        std::vector<double>{20.0, 20.0});
  const auto three = std::make_shared<const SpeedProfile>(std::vector<double>{-4.0, 2.0, 30.0},
                                                          std::vector<double>{17.5, 17.5, 17.5});
  const double eps = std::numeric_limits<double>::epsilon();
  const auto few_roundings = [&](double x0, double vt) {
    return 4.0 * eps * (std::abs(x0) + std::abs(vt));
  };
  for (const double t : {-0.3, 0.0, 0.01, 0.77, 1.9, 12.0}) {
    CHECK(std::abs(two->position(-3.0, t) - (-3.0 + 20.0 * t)) <= few_roundings(-3.0, 20.0 * t));
    CHECK(two->velocity(-3.0, t) == 20.0);
    CHECK(two->acceleration(-3.0, t) == 0.0);
    CHECK(std::abs(three->position(5.0, t) - (5.0 + 17.5 * t)) <= few_roundings(5.0, 17.5 * t));
  }
  CHECK(std::abs(three->travel_time(-10.0, 40.0) - 50.0 / 17.5) <= 4.0 * eps * (50.0 / 17.5));

  // Whole crossings, the half car on the default road and a moving force: the same histories.
  for (const bool force : {false, true}) {
    Scenario constant;
    if (force) constant.load = MovingForceLoad{1e5};
    constant.motion = VehicleMotion{20.0, force ? -1.0 : -3.0, 0.0};
    constant.solver.dt = 1e-3;
    Scenario profiled = constant;
    profiled.motion.profile = two;
    const CrossingResult a = simulate_crossing(constant), b = simulate_crossing(profiled);
    REQUIRE(a.history.n_rows() == b.history.n_rows());
    REQUIRE(a.history.n_columns() == b.history.n_columns());
    CHECK(a.n_approach_steps == b.n_approach_steps);
    for (std::size_t j = 0; j < a.history.n_columns(); ++j) {
      double scale = 0.0, difference = 0.0;
      for (std::size_t i = 0; i < a.history.n_rows(); ++i) {
        scale = std::max(scale, std::abs(a.history(i, j)));
        difference = std::max(difference, std::abs(a.history(i, j) - b.history(i, j)));
      }
      INFO("column " << j << ": largest difference " << difference << ", scale " << scale);
      CHECK(difference <= 1e-9 * scale);
    }
  }
}

TEST_CASE("speed profile: the coupled system at t is the constant-speed system there",
          "[vehicle]") {
  // With tyre damping the speed enters the convective terms: at each t the profile's system must
  // be the constant-speed system at the same place and speed (same matrix action and residual).
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const SmoothRoad road;
  const Vehicle vehicle(test::three_axle_truck(5e3));
  const auto profile = std::make_shared<const SpeedProfile>(std::vector<double>{0.0, 15.0},
                                                            std::vector<double>{25.0, 15.0});
  const VehicleMotion motion{25.0, -6.0, 0.0, profile};
  VehicleBridgeSystem system(bridge, vehicle, road, motion);
  const EffectiveCoefficients c{1.0, 0.0005, 1.6e-7};
  for (const double t : {0.3, 0.6, 0.9}) {
    Vector b(system.n_dofs());
    for (Index i = 0; i < b.size(); ++i) b[i] = std::sin(1.0 + 0.7 * static_cast<double>(i));
    const double v_t = motion.velocity(t), x_t = motion.position(t);
    CHECK(system.axle_position(0, t) == x_t);
    vbi::test::check_same_as_constant_speed(system, bridge, vehicle, road, c, t, x_t, v_t, b);
  }
}

TEST_CASE("speed profile: bad tables are refused saying which row", "[vehicle]") {
  using V = std::vector<double>;
  CHECK_THROWS_WITH(SpeedProfile(V{0.0}, V{20.0}), Catch::Contains("at least 2 rows"));
  CHECK_THROWS_WITH(SpeedProfile(V{0.0, 5.0, 5.0}, V{20.0, 18.0, 17.0}),
                    Catch::Contains("data row 3"));
  CHECK_THROWS_WITH(SpeedProfile(V{0.0, 5.0}, V{20.0, 0.0}), Catch::Contains("> 0"));
  CHECK_THROWS_WITH(SpeedProfile(V{0.0, 5.0}, V{-1.0, 2.0}), Catch::Contains("data row 1"));
  CHECK_THROWS_AS(SpeedProfile(V{0.0, 5.0}, V{20.0, NAN}), std::invalid_argument);
  CHECK_THROWS_AS(SpeedProfile(V{0.0, 5.0}, V{20.0}), std::invalid_argument);
}
