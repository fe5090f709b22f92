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
// transit of 1/20 of mode j's half wave, split at the instants the force enters and leaves the span (f_j has a kink there). With a = 0 it
// reproduces FrybaMovingForce's closed form (validation/vehicle_motion checks that first).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fryba_series.hpp"

namespace vbi::reference {

class AcceleratingForceSeries {
 public:
  /// beam; P [N] downward; x0 [m]; v0 [m/s] > 0; a [m/s²]; ζ_j; n_modes ≥ 1.
  AcceleratingForceSeries(const SimplySupportedBeam& beam, double force, double x0, double v0,
                          double acceleration, const ModalDampingRatio& zeta, int n_modes)
      : beam_(beam), force_(force), x0_(x0), v0_(v0), a_(acceleration), n_modes_(n_modes) {
    if (!(v0 > 0.0)) throw std::invalid_argument("AcceleratingForceSeries: v0 must be > 0");
    for (int j = 1; j <= n_modes; ++j) zeta_.push_back(zeta ? zeta(j) : 0.0);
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
  /// deflection at 20 modes).
  void point_history(double x, const std::vector<double>& times, std::vector<double>& w,
                     std::vector<double>& w_tt, bool static_correction = true) const {
    const double t_in = time_at(0.0), t_out = time_at(beam_.length);
    w.assign(times.size(), 0.0);
    w_tt.assign(times.size(), 0.0);
    for (int j = 1; j <= n_modes_; ++j) {
      const double omega = beam_.circular_frequency(j), zeta = zeta_[j - 1];
      const double phi = beam_.mode_shape(j, x);
      double q = 0.0, dq = 0.0;
      for (std::size_t k = 1; k < times.size(); ++k) {
        // Advance (q, q') from times[k−1] to times[k], in pieces split at entry and exit.
        std::vector<double> cuts{times[k - 1]};
        for (const double e : {t_in, t_out})
          if (e > times[k - 1] && e < times[k]) cuts.push_back(e);
        cuts.push_back(times[k]);
        for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
          advance(j, omega, zeta, cuts[c], cuts[c + 1], q, dq);
        const double f = forcing(j, times[k]);
        w[k] += phi * q;
        if (static_correction) w[k] -= phi * f / (omega * omega);
        w_tt[k] += phi * (f - 2.0 * zeta * omega * dq - omega * omega * q);
      }
    }
    if (static_correction)
      for (std::size_t k = 0; k < times.size(); ++k)
        w[k] += static_deflection(beam_, force_, position(times[k]), x);
  }

 private:
  /// f_j(t) = (2P/(μL)) sin(jπx/L) while the force is on the span [m/s²].
  double forcing(int j, double t) const {
    const double x = position(t);
    if (x < 0.0 || x > beam_.length) return 0.0;
    return 2.0 * force_ / beam_.mass() * beam_.mode_shape(j, x);
  }

  /// (q, q') from t0 to t1: free vibration plus the Duhamel integral of the forcing in [t0, t1].
  void advance(int j, double omega, double zeta, double t0, double t1, double& q,
               double& dq) const {
    const double h = t1 - t0;
    const SdofResponse free = sdof_free_vibration(omega, zeta, q, dq, h);
    q = free.q;
    dq = free.dq;
    // Sub-panels short against the mode's period and the force's transit of a half wave.
    const double panel = std::min(0.2 / omega, 0.05 * beam_.length / (j * std::abs(v0_) + 1e-300));
    const int n = std::max(1, static_cast<int>(std::ceil(h / panel)));
    static constexpr double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                        0.5384693101056831, 0.9061798459386640};
    static constexpr double weights[5] = {0.2369268850561891, 0.4786286704993665,
                                          0.5688888888888889, 0.4786286704993665,
                                          0.2369268850561891};
    for (int p = 0; p < n; ++p) {
      const double a = t0 + h * p / n, b = t0 + h * (p + 1) / n;
      for (int g = 0; g < 5; ++g) {
        const double tau = 0.5 * (a + b) + 0.5 * (b - a) * nodes[g];
        const double f = forcing(j, tau);
        if (f == 0.0) continue;
        // The impulse response g(t1 − τ) and its derivative: the free vibration from (0, 1).
        const SdofResponse kernel = sdof_free_vibration(omega, zeta, 0.0, 1.0, t1 - tau);
        const double wgt = 0.5 * (b - a) * weights[g] * f;
        q += wgt * kernel.q;
        dq += wgt * kernel.dq;
      }
    }
  }

  SimplySupportedBeam beam_;
  double force_, x0_, v0_, a_;
  int n_modes_;
  std::vector<double> zeta_;
};

}  // namespace vbi::reference
