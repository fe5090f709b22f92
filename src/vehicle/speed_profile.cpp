#include "vbi/vehicle/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace vbi {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

/// x after a time τ from a point of speed v on a segment of slope g [m] (relative to that point).
double advance(double v, double g, double tau) {
  return g == 0.0 ? v * tau : v * std::expm1(g * tau) / g;
}

/// The time to travel d from a point of speed v on a segment of slope g [s].
double duration(double v, double g, double d) {
  return g == 0.0 ? d / v : std::log1p(g * d / v) / g;
}

}  // namespace

SpeedProfile::SpeedProfile(const std::vector<double>& x, const std::vector<double>& speed,
                           std::string source)
    : x_in_(x), v_in_(speed), source_(std::move(source)) {
  if (x.size() != speed.size())
    throw std::invalid_argument("the positions and speeds differ in number");
  if (x.size() < 2)
    throw std::invalid_argument("needs at least 2 rows, has " + std::to_string(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string row = "data row " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(x[i])) throw std::invalid_argument(row + "x must be finite");
    if (!(std::isfinite(speed[i]) && speed[i] > 0.0))
      throw std::invalid_argument(row + "the speed " + number(speed[i]) +
                                  " must be finite and > 0 [m/s]");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw std::invalid_argument(row + "x = " + number(x[i]) +
                                  " must be greater than the previous row's " + number(x[i - 1]));
  }
  // Segment 0 (−inf, x_0) at v_0, one segment per pair of rows, the last [x_{m−1}, +inf) at
  // v_{m−1}; constant segments next to each other merged.
  b_ = {-inf};
  v_ = {speed.front()};
  g_ = {0.0};
  const auto add = [&](double base, double v, double g) {
    if (g == 0.0 && g_.back() == 0.0) return;  // continues a constant segment
    b_.push_back(base);
    v_.push_back(v);
    g_.push_back(g);
  };
  for (std::size_t i = 1; i < x.size(); ++i)
    add(x[i - 1], speed[i - 1], (speed[i] - speed[i - 1]) / (x[i] - x[i - 1]));
  add(x.back(), speed.back(), 0.0);
  b_.push_back(inf);
  const std::size_t n = g_.size();
  T_.assign(n + 1, 0.0);
  T_[0] = -inf;
  for (std::size_t k = 1; k + 1 < n; ++k) T_[k + 1] = T_[k] + duration(v_[k], g_[k], b_[k + 1] - b_[k]);
  T_[n] = inf;
}

std::size_t SpeedProfile::segment_of(double x) const {
  return static_cast<std::size_t>(std::upper_bound(b_.begin() + 1, b_.end() - 1, x) - b_.begin()) -
         1;
}

std::size_t SpeedProfile::segment_at(double T) const {
  return static_cast<std::size_t>(std::upper_bound(T_.begin() + 1, T_.end() - 1, T) - T_.begin()) -
         1;
}

double SpeedProfile::time_in(std::size_t k, double x) const {
  return duration(v_[k], g_[k], x - b_[k]);
}

double SpeedProfile::speed_at(double x) const {
  const std::size_t k = segment_of(x);
  return k == 0 ? v_[0] : v_[k] + g_[k] * (x - b_[k]);
}

double SpeedProfile::travel_time(double x0, double x1) const {
  const std::size_t k0 = segment_of(x0), k1 = segment_of(x1);
  if (k0 == k1) return duration(speed_at(x0), g_[k0], x1 - x0);
  // On the common clock (T = 0 at b_[1]); segment 0 reaches b_[1] at speed v_[0].
  const auto clock = [&](std::size_t k, double x) {
    return k == 0 ? (x - b_[1]) / v_[0] : T_[k] + time_in(k, x);
  };
  return clock(k1, x1) - clock(k0, x0);
}

SpeedProfile::Local SpeedProfile::locate(double x0, double t) const {
  const std::size_t s = segment_of(x0);
  const double v0 = speed_at(x0);
  const double begin = s == 0 ? -inf : -duration(v0, g_[s], b_[s] - x0);
  const double end = s + 1 == g_.size() ? inf : duration(v0, g_[s], b_[s + 1] - x0);
  if (t >= begin && t < end) return {s, x0, v0, g_[s], t};
  const double T = (s == 0 ? (x0 - b_[1]) / v_[0] : T_[s] + time_in(s, x0)) + t;
  const std::size_t j = segment_at(T);
  if (j == 0) return {0, b_[1], v_[0], 0.0, T};
  return {j, b_[j], v_[j], g_[j], T - T_[j]};
}

double SpeedProfile::position(double x0, double t) const {
  const Local l = locate(x0, t);
  return l.base + advance(l.v_base, l.slope, l.tau);
}

double SpeedProfile::velocity(double x0, double t) const {
  const Local l = locate(x0, t);
  return l.slope == 0.0 ? l.v_base : l.v_base * std::exp(l.slope * l.tau);
}

double SpeedProfile::acceleration(double x0, double t) const {
  const Local l = locate(x0, t);
  return l.slope == 0.0 ? 0.0 : l.slope * l.v_base * std::exp(l.slope * l.tau);
}

}  // namespace vbi
