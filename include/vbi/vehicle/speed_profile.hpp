#pragma once
/// \file
/// A speed profile v(x) of the front axle: piecewise linear in the position x between the rows of
/// a table (x_k, v_k), x strictly increasing, v_k > 0, and constant (the end value) before the
/// first row and after the last (`vehicle.speed_profile`). The motion dx/dt = v(x) has a closed
/// form on each segment v = v_k + g (x − x_k), g = (v_{k+1} − v_k)/(x_{k+1} − x_k)
/// (docs/theory.md §0, Coordinates):
///   time from x_k to x:   ln(v(x)/v_k)/g        (Δx/v_k when g = 0)
///   position at τ after:  x_k + v_k expm1(g τ)/g,   speed v_k exp(g τ),   acceleration g v.
/// Consecutive constant-speed segments are merged, so that a table of one speed is one segment
/// and its motion from x0 is exactly x0 + v t (bit-identical to a constant speed). Evaluation
/// allocates nothing; each call finds its segment by bisection.

#include <string>
#include <vector>

namespace vbi {

class SpeedProfile {
 public:
  /// x [m] strictly increasing, speeds [m/s] finite and > 0, at least 2 rows; `source` names the
  /// file (reports). Throws std::invalid_argument saying which row and why.
  SpeedProfile(const std::vector<double>& x, const std::vector<double>& speed,
               std::string source = "");

  /// v(x) [m/s].
  double speed_at(double x) const;
  /// The signed time to travel from x0 to x1 [s] (negative for x1 < x0).
  double travel_time(double x0, double x1) const;
  /// The front-axle position at t [m] of a vehicle at x0 at t = 0 (any sign of t).
  double position(double x0, double t) const;
  /// Its speed at t [m/s].
  double velocity(double x0, double t) const;
  /// Its acceleration at t, g v [m/s²] (the right-hand value at a row).
  double acceleration(double x0, double t) const;

  const std::string& source() const { return source_; }
  /// The table as given.
  const std::vector<double>& x() const { return x_in_; }
  const std::vector<double>& speed() const { return v_in_; }

 private:
  /// The motion at t from x0: segment index, its start b, speed there, slope, time since b.
  struct Local {
    std::size_t k;
    double base, v_base, slope, tau;
  };
  Local locate(double x0, double t) const;
  /// The segment containing x: b_[k] <= x < b_[k+1] (b_[0] = −inf, b_.back() = +inf).
  std::size_t segment_of(double x) const;
  /// The segment reached at time T on the common clock (T_[k] <= T < T_[k+1]).
  std::size_t segment_at(double T) const;
  /// Time within segment k from its start to x (x in the segment; k > 0).
  double time_in(std::size_t k, double x) const;

  std::vector<double> x_in_, v_in_;
  std::string source_;
  /// Segments k = 0 .. n−1 over [b_[k], b_[k+1]): speed v_[k] at b_[k] (k > 0; the speed of
  /// segment 0 is constant v_[0]), slope g_[k]; T_[k] the time at b_[k] on a clock with
  /// T = 0 at b_[1] (T_[0] = −inf, T_[n] = +inf).
  std::vector<double> b_, v_, g_, T_;
};

}  // namespace vbi
