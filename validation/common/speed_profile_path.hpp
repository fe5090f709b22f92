// The path x(t) of a vehicle whose speed is a piecewise-linear function of its position, v(x)
// (the table (x_k, v_k); the end values before the first row and after the last), computed
// NUMERICALLY, independently of include/vbi's closed form (SpeedProfile): classical RK4 of
// dx/dt = v(x) from x(0) = x0 on a uniform grid of step h, and between the grid points the cubic
// Hermite interpolant of (x_i, v(x_i)). Error: RK4 is O(h⁴) within a segment; a step over a row
// (a kink of v) loses that order, with a local error ~ h² v |Δg| (Δg the jump of dv/dx), so at
// h = 1e-5 s the path is good to ~1e-9 m, and the interpolant (O(h⁴)) likewise.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace vbi::reference {

class SpeedProfilePath {
 public:
  /// rows x (increasing) and speeds (> 0); x0 the position at t = 0; the path over [0, t_end] at
  /// step h [s].
  SpeedProfilePath(std::vector<double> x, std::vector<double> v, double x0, double t_end,
                   double h)
      : rows_x_(std::move(x)), rows_v_(std::move(v)), h_(h) {
    if (rows_x_.size() < 2 || rows_x_.size() != rows_v_.size() || !(h > 0.0))
      throw std::invalid_argument("SpeedProfilePath: bad table or step");
    const auto n = static_cast<std::size_t>(std::ceil(t_end / h)) + 1;
    x_.resize(n + 1);
    x_[0] = x0;
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = x_[i];
      const double k1 = speed(xi), k2 = speed(xi + 0.5 * h * k1), k3 = speed(xi + 0.5 * h * k2),
                   k4 = speed(xi + h * k3);
      x_[i + 1] = xi + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }

  /// v(x) by linear interpolation of the table [m/s].
  double speed(double x) const {
    if (x <= rows_x_.front()) return rows_v_.front();
    if (x >= rows_x_.back()) return rows_v_.back();
    std::size_t k = 1;
    while (x > rows_x_[k]) ++k;
    const double w = (x - rows_x_[k - 1]) / (rows_x_[k] - rows_x_[k - 1]);
    return rows_v_[k - 1] + w * (rows_v_[k] - rows_v_[k - 1]);
  }
  /// The largest speed of the table [m/s].
  double max_speed() const { return *std::max_element(rows_v_.begin(), rows_v_.end()); }

  /// x(t) [m], 0 <= t <= t_end.
  double position(double t) const {
    const std::size_t i = std::min(static_cast<std::size_t>(std::max(0.0, t / h_)), x_.size() - 2);
    const double s = (t - static_cast<double>(i) * h_) / h_;
    const double x0 = x_[i], x1 = x_[i + 1], d0 = h_ * speed(x0), d1 = h_ * speed(x1);
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * x1 +
           (s3 - s2) * d1;
  }
  /// The time at which x(t) = x [s] (x within the path), by bisection on the interpolant.
  double time_at(double x) const {
    if (x <= x_.front()) return 0.0;
    const auto it = std::lower_bound(x_.begin(), x_.end(), x);
    if (it == x_.end()) throw std::out_of_range("SpeedProfilePath: x beyond the path");
    const auto i = static_cast<std::size_t>(it - x_.begin()) - 1;
    double lo = static_cast<double>(i) * h_, hi = lo + h_;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (position(mid) < x ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

 private:
  std::vector<double> rows_x_, rows_v_;
  double h_;
  std::vector<double> x_;  ///< x at t = i h
};

}  // namespace vbi::reference
