#pragma once
/// \file
/// Newmark-β's and Wilson-θ's corrector written entry by entry, for a pass that takes a whole
/// step over the bridge at once (the fused step, docs/theory.md §4.8): from the old u, v, a of an
/// entry and a*, the solution of the step's solve there, the new u, v, a. The formulas are those
/// of the integrators' own passes (src/time/newmark.cpp, src/time/wilson_theta.cpp), in their
/// order; where a formula needs ũ or ṽ, the corrector recomputes them with
/// LinearPredictor::predict, the expression the integrators store them with.

#include "vbi/time/linear_predictor.hpp"

namespace vbi {

/// Newmark-β: a' = a*, u' = ũ + β Δt² a', v' = ṽ + γ Δt a'.
struct NewmarkCorrector {
  LinearPredictor predictor;
  double b_u = 0.0;  ///< β Δt² [s²]
  double b_v = 0.0;  ///< γ Δt [s]
  /// u, v, a: the old values in, the new ones out; `solved` = a*. T: double, or a
  /// vector-extension pair of doubles (the same operations in each lane).
  template <class T>
  void correct(T& u, T& v, T& a, T solved) const {
    T u_predicted, v_predicted;
    predictor.predict(u, v, a, u_predicted, v_predicted);
    a = solved;
    u = u_predicted + b_u * a;
    v = v_predicted + b_v * a;
  }
};

/// Wilson-θ back from t + θΔt to t + Δt: a' = a + (a* − a)/θ, u' = u + (Δt v + Δt²/6 (a' + 2a)),
/// v' = v + Δt/2 (a' + a).
struct WilsonCorrector {
  double dt = 0.0;     ///< Δt [s]
  double theta = 0.0;  ///< θ [-]
  double du = 0.0;     ///< Δt²/6 [s²]
  double dv = 0.0;     ///< Δt/2 [s]
  template <class T>
  void correct(T& u, T& v, T& a, T solved) const {
    const T a_old = a;
    const T a_new = a_old + (solved - a_old) / theta;
    a = a_new;
    u += dt * v + du * (a_new + 2.0 * a_old);
    v += dv * (a_new + a_old);
  }
};

}  // namespace vbi
