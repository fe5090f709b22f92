#pragma once
// Exact free vibration of a uniform Euler–Bernoulli beam for the support cases of the bridges
// verification (docs/theory.md §2.4): the roots βL of the characteristic equations, found by
// scanning a determinant for sign changes and bisecting, and the exact mode shapes of the
// clamped–clamped beam for a moving-force modal series. Shares no code with include/vbi: the
// general solution w = A cos βx + B sin βx + C cosh βx + D sinh βx and the boundary conditions,
// written out here from the beam equation EJ w'''' = μ ω² w (ω = β² √(EJ/μ)).
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

namespace vbi::reference {

/// The 4 basis functions and their first three derivatives at x, for wavenumber β: row k is
/// d^k/dx^k of [cos βx, sin βx, cosh βx, sinh βx].
inline Eigen::Matrix4d beam_basis(double beta, double x) {
  const double c = std::cos(beta * x), s = std::sin(beta * x);
  const double ch = std::cosh(beta * x), sh = std::sinh(beta * x);
  Eigen::Matrix4d m;
  m << c, s, ch, sh,                                                     //
      -beta * s, beta * c, beta * sh, beta * ch,                         //
      -beta * beta * c, -beta * beta * s, beta * beta * ch, beta * beta * sh,  //
      beta * beta * beta * s, -beta * beta * beta * c, beta * beta * beta * sh,
      beta * beta * beta * ch;
  return m;
}

/// One end's two boundary conditions as rows acting on the derivative vector
/// [w, w', w'', w'''] at that end.
struct EndCondition {
  Eigen::Matrix<double, 2, 4> rows;
};
inline EndCondition clamped_end() {  // w = 0, w' = 0
  EndCondition e;
  e.rows << 1, 0, 0, 0, 0, 1, 0, 0;
  return e;
}
inline EndCondition pinned_end() {  // w = 0, w'' = 0
  EndCondition e;
  e.rows << 1, 0, 0, 0, 0, 0, 1, 0;
  return e;
}
inline EndCondition free_end() {  // w'' = 0, w''' = 0
  EndCondition e;
  e.rows << 0, 0, 1, 0, 0, 0, 0, 1;
  return e;
}
/// Moment-free with a vertical spring k [N/m]: w'' = 0 and EJ w''' = sign·k w, with sign = −1 at
/// the left end (x = 0) and +1 at the right (from the boundary terms of the beam's energy).
inline EndCondition spring_end(double k_over_ej, bool left) {
  EndCondition e;
  e.rows << 0, 0, 1, 0, (left ? k_over_ej : -k_over_ej), 0, 0, 1;
  return e;
}

/// det of the 4×4 system for β, length L: rows from the left end at 0 and the right at L.
inline double characteristic(double beta, double length, const EndCondition& left,
                             const EndCondition& right) {
  Eigen::Matrix4d a;
  a.topRows<2>() = left.rows * beam_basis(beta, 0.0);
  a.bottomRows<2>() = right.rows * beam_basis(beta, length);
  // Scale the hyperbolic growth out (the roots are unchanged): keeps the scan's sign test sound.
  return a.determinant() / std::max(1.0, std::cosh(beta * length));
}

/// The lowest `count` roots β [1/m] of `f` on [1e-3 beta_max, beta_max], by a fine scan for sign
/// changes and bisection to machine precision. (Near β = 0 the determinant of a clamped beam is
/// round-off around zero and changes sign spuriously: roots below the scan's start are not
/// sought; every case here has β1 L > 1.8.)
inline std::vector<double> roots(const std::function<double(double)>& f, double beta_max,
                                 int count, int n_scan = 200000) {
  std::vector<double> out;
  double a = beta_max * 1e-3, fa = f(a);
  for (int i = 1; i <= n_scan && static_cast<int>(out.size()) < count; ++i) {
    const double b = beta_max * i / n_scan, fb = f(b);
    if ((fa < 0) != (fb < 0)) {
      double lo = a, hi = b, flo = fa;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
        if ((fm < 0) == (flo < 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      out.push_back(0.5 * (lo + hi));
    }
    a = b;
    fa = fb;
  }
  return out;
}

/// Circular frequency of wavenumber β: ω = β² √(EJ/μ) [rad/s].
inline double omega_of(double beta, double ej, double mu) { return beta * beta * std::sqrt(ej / mu); }

/// Clamped–clamped mode n's shape φ(x) = cosh βx − cos βx − σ (sinh βx − sin βx),
/// σ = (cosh βL − cos βL)/(sinh βL − sin βL).
struct ClampedMode {
  double beta, sigma;
  double operator()(double x) const {
    return std::cosh(beta * x) - std::cos(beta * x) -
           sigma * (std::sinh(beta * x) - std::sin(beta * x));
  }
};
inline ClampedMode clamped_mode(double beta, double length) {
  const double bl = beta * length;
  return {beta, (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl))};
}

}  // namespace vbi::reference
