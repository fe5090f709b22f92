// A constant force moving with constant acceleration over a simply supported Euler–Bernoulli beam,
// by its exact sine modes and the Duhamel integral evaluated by quadrature.
//
// Independent reference for the FE code's variable speed (docs/theory.md §0, Coordinates): it
// shares no code with include/vbi (only the beam, damping and SDOF kernels of fryba_series.hpp).
// w DOWNWARD positive, as in Frýba (1972), ch. 1:
//   x(t) = x0 + v0 t + a t²/2   (the force's position; it acts while 0 ≤ x(t) ≤ L),
//   q_j'' + 2 ζ_j ω_j q_j' + ω_j² q_j = f_j(t) = (2P/(μL)) sin(jπ x(t)/L),  q_j(0) = q_j'(0) = 0.
// The state is carried exactly from one output time to the next: free vibration of (q, q') over
// the interval plus the Duhamel integral ∫ g(t_{k+1} − τ) f_j(τ) dτ (and g' for q') of the force
// within it, by 5-point Gauss–Legendre on sub-panels shorter than 0.2/ω_j and than the force's
// transit of 1/20 of mode j's half wave at v0, split at the instants the force enters and leaves
// the span (f_j has a kink there): ForcePathSeries (force_path_series.hpp) on this path. With a = 0 it
// reproduces FrybaMovingForce's closed form (validation/vehicle_motion checks that first).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "force_path_series.hpp"
#include "fryba_series.hpp"

namespace vbi::reference {

class AcceleratingForceSeries {
 public:
  /// beam; P [N] downward; x0 [m]; v0 [m/s] > 0; a [m/s²]; ζ_j; n_modes ≥ 1.
  AcceleratingForceSeries(const SimplySupportedBeam& beam, double force, double x0, double v0,
                          double acceleration, const ModalDampingRatio& zeta, int n_modes)
      : beam_(beam),
        force_(force),
        x0_(x0),
        v0_(v0),
        a_(acceleration),
        n_modes_(n_modes),
        zeta_(zeta) {
    if (!(v0 > 0.0)) throw std::invalid_argument("AcceleratingForceSeries: v0 must be > 0");
  }

  /// Position of the force at t [s] [m].
  double position(double t) const { return x0_ + v0_ * t + 0.5 * a_ * t * t; }
  /// First t ≥ 0 at which the force reaches x ≥ x0 [s]; +inf if it stops before (a < 0).
  double time_at(double x) const {
    const double d = x - x0_;
    if (d <= 0.0) return 0.0;
    if (a_ == 0.0) return d / v0_;
    const double disc = v0_ * v0_ + 2.0 * a_ * d;
    if (disc < 0.0) return std::numeric_limits<double>::infinity();
    return 2.0 * d / (v0_ + std::sqrt(disc));  // the smaller root, without cancellation
  }

  /// Point histories: w(x, t_k) DOWNWARD [m] (and its acceleration [m/s²], modes only) at the
  /// increasing times `times` (times[0] = 0). With `static_correction` the modes beyond n_modes
  /// are added quasi-statically (the mode-acceleration method): the exact static deflection under
  /// the force minus its first n_modes modal terms f_j φ_j(x)/ω_j², which leaves a truncation
  /// error of the dynamic part of the high modes only (the quasi-static part alone is ~4e-5 of the
  /// deflection at 20 modes). The quadrature is ForcePathSeries's (force_path_series.hpp), on
  /// this path, its panels set by v0.
  void point_history(double x, const std::vector<double>& times, std::vector<double>& w,
                     std::vector<double>& w_tt, bool static_correction = true) const {
    const ForcePathSeries series(
        beam_, force_, [this](double t) { return position(t); }, time_at(0.0),
        time_at(beam_.length), std::abs(v0_), zeta_, n_modes_);
    series.point_history(x, times, w, w_tt, static_correction);
  }

 private:
  SimplySupportedBeam beam_;
  double force_, x0_, v0_, a_;
  int n_modes_;
  ModalDampingRatio zeta_;
};

}  // namespace vbi::reference
