// A constant force moving along ANY given path x(t) over a simply supported Euler–Bernoulli beam,
// by its exact sine modes and the Duhamel integral evaluated by quadrature: the generalisation of
// accelerating_force_series.hpp (which is this series on x(t) = x0 + v0 t + a t²/2).
//
// Independent reference for the FE code's variable speed (docs/theory.md §0, Coordinates): it
// shares no code with include/vbi (only the beam, damping and SDOF kernels of fryba_series.hpp);
// the path is whatever the caller computes, e.g. speed_profile_path.hpp (RK4 of dx/dt = v(x)).
// w DOWNWARD positive, as in Frýba (1972), ch. 1:
//   x(t) given, non-decreasing (the force acts while 0 ≤ x(t) ≤ L, entering at t_in, leaving at
//   t_out),
//   q_j'' + 2 ζ_j ω_j q_j' + ω_j² q_j = f_j(t) = (2P/(μL)) sin(jπ x(t)/L),  q_j(0) = q_j'(0) = 0.
// The state is carried exactly from one output time to the next: free vibration of (q, q') over
// the interval plus the Duhamel integral ∫ g(t_{k+1} − τ) f_j(τ) dτ (and g' for q') of the force
// within it, by 5-point Gauss–Legendre on sub-panels shorter than 0.2/ω_j and than the transit of
// 1/20 of mode j's half wave at `panel_speed`, split at t_in and t_out (f_j has a kink there).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "fryba_series.hpp"

namespace vbi::reference {

class ForcePathSeries {
 public:
  /// beam; P [N] downward; the path x(t) [m]; the times it enters (x = 0) and leaves (x = L) [s];
  /// panel_speed [m/s] > 0, the speed that sets the quadrature panels (the path's largest); ζ_j;
  /// n_modes ≥ 1.
  ForcePathSeries(const SimplySupportedBeam& beam, double force,
                  std::function<double(double)> position, double t_in, double t_out,
                  double panel_speed, const ModalDampingRatio& zeta, int n_modes)
      : beam_(beam),
        force_(force),
        position_(std::move(position)),
        t_in_(t_in),
        t_out_(t_out),
        panel_speed_(panel_speed),
        n_modes_(n_modes) {
    if (!(panel_speed > 0.0)) throw std::invalid_argument("ForcePathSeries: speed must be > 0");
    for (int j = 1; j <= n_modes; ++j) zeta_.push_back(zeta ? zeta(j) : 0.0);
  }

  double position(double t) const { return position_(t); }

  /// Point histories: w(x, t_k) DOWNWARD [m] (and its acceleration [m/s²], modes only) at the
  /// increasing times `times` (times[0] = 0). With `static_correction` the modes beyond n_modes
  /// are added quasi-statically (the mode-acceleration method): the exact static deflection under
  /// the force minus its first n_modes modal terms f_j φ_j(x)/ω_j².
  void point_history(double x, const std::vector<double>& times, std::vector<double>& w,
                     std::vector<double>& w_tt, bool static_correction = true) const {
    w.assign(times.size(), 0.0);
    w_tt.assign(times.size(), 0.0);
    for (int j = 1; j <= n_modes_; ++j) {
      const double omega = beam_.circular_frequency(j), zeta = zeta_[j - 1];
      const double phi = beam_.mode_shape(j, x);
      double q = 0.0, dq = 0.0;
      for (std::size_t k = 1; k < times.size(); ++k) {
        // Advance (q, q') from times[k−1] to times[k], in pieces split at entry and exit.
        std::vector<double> cuts{times[k - 1]};
        for (const double e : {t_in_, t_out_})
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
    const double panel = std::min(0.2 / omega, 0.05 * beam_.length / (j * panel_speed_ + 1e-300));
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
  double force_;
  std::function<double(double)> position_;
  double t_in_, t_out_, panel_speed_;
  int n_modes_;
  std::vector<double> zeta_;
};

}  // namespace vbi::reference
