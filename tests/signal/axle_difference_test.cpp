#include "vbi/signal/axle_difference.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

constexpr double pi = 3.14159265358979323846;

}  // namespace

TEST_CASE("axle difference: delay a multiple of dt is exact", "[signal][axle]") {
  // The rear axle sees exactly what the front saw `delay` earlier: rear[j] = front[j - m].
  const double dt = 0.001;                 // [s]
  const double spacing = 5.5, speed = 22;  // [m], [m/s] -> delay 0.25 s = 250 steps
  const double delay = spacing / speed;
  const std::size_t m = 250;
  std::vector<double> front(2000), rear(2000);
  for (std::size_t i = 0; i < front.size(); ++i) {
    front[i] = std::sin(0.37 * static_cast<double>(i)) + 0.01 * static_cast<double>(i % 7);
  }
  for (std::size_t j = 0; j < rear.size(); ++j) rear[j] = j >= m ? front[j - m] : 99.0;
  const std::vector<double> d = vbi::time_shifted_difference(front, rear, dt, delay, 0, 1750);
  REQUIRE(d.size() == 1750);
  for (const double v : d) CHECK(v == 0.0);
  // A sub-range gives the same values, indexed from i_begin.
  const std::vector<double> part = vbi::time_shifted_difference(front, rear, dt, delay, 100, 200);
  REQUIRE(part.size() == 100);
  CHECK(part[0] == 0.0);
  // It really is rear(t + delay) - front(t): perturb one rear sample.
  rear[260] += 1.0;
  CHECK(vbi::time_shifted_difference(front, rear, dt, delay, 10, 11)[0] ==
        Approx(1.0).epsilon(1e-15));
}

TEST_CASE("axle difference: delay between samples, within the interpolation bound",
          "[signal][axle]") {
  // front(t) = g(t), rear(t) = g(t - delay): D(t) = rear interpolated at t + delay - g(t), whose
  // error is that of linear interpolation of g, |D| <= dt²/8 max|g''| = dt²/8 (2πf)² A.
  const double dt = 0.002, delay = 0.2637, amplitude = 1.7, f = 3.1;
  const auto g = [&](double t) { return amplitude * std::sin(2.0 * pi * f * t + 0.4); };
  std::vector<double> front(1500), rear(1500);
  for (std::size_t i = 0; i < front.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    front[i] = g(t);
    rear[i] = g(t - delay);
  }
  const auto [b, e] = vbi::samples_on_interval(0.0, 2.0, dt, front.size());
  const std::vector<double> d = vbi::time_shifted_difference(front, rear, dt, delay, b, e);
  const double bound = dt * dt / 8.0 * std::pow(2.0 * pi * f, 2) * amplitude;
  double worst = 0.0;
  for (const double v : d) worst = std::max(worst, std::abs(v));
  INFO("max |D| = " << worst << ", bound " << bound);
  CHECK(worst <= bound * (1.0 + 1e-9));
  CHECK(worst > 0.2 * bound);  // the bound is tight, not vacuous

  // A linear signal is interpolated exactly.
  for (std::size_t i = 0; i < front.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    front[i] = 0.3 + 2.0 * t;
    rear[i] = 0.3 + 2.0 * (t - delay);
  }
  for (const double v : vbi::time_shifted_difference(front, rear, dt, delay, 0, 1000)) {
    CHECK(v == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("axle difference: negative delay and errors", "[signal][axle]") {
  std::vector<double> front(100), rear(100);
  for (std::size_t i = 0; i < 100; ++i) {
    front[i] = static_cast<double>(i);
    rear[i] = static_cast<double>(i) + 0.5;
  }
  // rear(t - 2 dt) - front(t) = (i - 2 + 0.5) - i.
  const std::vector<double> d = vbi::time_shifted_difference(front, rear, 0.01, -0.02, 2, 100);
  for (const double v : d) CHECK(v == Approx(-1.5).epsilon(1e-14));
  CHECK(vbi::time_shifted_difference(front, rear, 0.01, 0.0, 5, 5).empty());

  // Past the rear record: 99 + 0.5 steps > 99.
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.01, 0.005, 0, 100),
                  std::invalid_argument);
  CHECK_NOTHROW(vbi::time_shifted_difference(front, rear, 0.01, 0.005, 0, 99));
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.01, 0.1, 90, 91),
                  std::invalid_argument);
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.01, -0.03, 2, 10),
                  std::invalid_argument);
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.0, 0.1, 0, 10),
                  std::invalid_argument);
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.01, std::nan(""), 0, 10),
                  std::invalid_argument);
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.01, 0.0, 10, 5),
                  std::invalid_argument);
  CHECK_THROWS_AS(vbi::time_shifted_difference(front, rear, 0.01, 0.0, 0, 101),
                  std::invalid_argument);
}

TEST_CASE("samples_on_interval includes both ends, despite rounding", "[signal][axle]") {
  using Range = std::pair<std::size_t, std::size_t>;
  CHECK(vbi::samples_on_interval(0.3, 0.7, 0.1, 100) == Range{3, 8});  // 0.3/0.1 = 2.9999...
  CHECK(vbi::samples_on_interval(0.25, 0.75, 0.1, 100) == Range{3, 8});
  CHECK(vbi::samples_on_interval(-1.0, 0.05, 0.1, 100) == Range{0, 1});
  CHECK(vbi::samples_on_interval(5.0, 50.0, 0.1, 100) == Range{50, 100});  // clipped to n
  CHECK(vbi::samples_on_interval(0.0, 9.9, 0.1, 100) == Range{0, 100});
  // Empty: between two samples, before the record, after it.
  const Range between = vbi::samples_on_interval(0.31, 0.39, 0.1, 100);
  CHECK(between.first == between.second);
  const Range before = vbi::samples_on_interval(-2.0, -1.0, 0.1, 100);
  CHECK(before.first == before.second);
  const Range after = vbi::samples_on_interval(20.0, 30.0, 0.1, 100);
  CHECK(after.first == after.second);
  CHECK_THROWS_AS(vbi::samples_on_interval(1.0, 0.5, 0.1, 100), std::invalid_argument);
  CHECK_THROWS_AS(vbi::samples_on_interval(0.0, 1.0, 0.0, 100), std::invalid_argument);
}
