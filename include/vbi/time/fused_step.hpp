#pragma once
/// \file
/// Newmark-β's and Wilson-θ's step written entry by entry, for a system that takes the whole step
/// in its own fused passes (SecondOrderSystem::take_fused_step). Both rules are
///   predict ũ = u + h v + c_u a, ṽ = v + c_v a (linear_predictor.hpp);
///   solve (cm M + cc C + ck K)(t*) a* = f(t*) − C ṽ − K ũ at the evaluation time t*;
///   correct u, v, a from the old values and a*.
/// An integrator's own passes store ũ and ṽ and read them back; a fused pass recomputes them from
/// u, v, a with the same expression (the same bits) where it needs them. The corrector's
/// formulas are exactly those of the integrators' general loops (newmark.cpp, wilson_theta.cpp):
/// the fused path is tested bit for bit against them (tests/coupling/fused_step_test.cpp).

#include <variant>

#include "vbi/time/integrator.hpp"

namespace vbi {

/// ũ = u + h v + c_u a, ṽ = v + c_v a.
struct LinearPredictor {
  double h = 0.0;    ///< [s]
  double c_u = 0.0;  ///< [s²]
  double c_v = 0.0;  ///< [s]
  /// T: double, or a vector-extension pair of doubles (the same operations in each lane).
  template <class T>
  void predict(T u, T v, T a, T& u_next, T& v_next) const {
    u_next = u + h * v + c_u * a;
    v_next = v + c_v * a;
  }
};

/// Newmark-β: a' = a*, u' = ũ + β Δt² a', v' = ṽ + γ Δt a'.
struct NewmarkCorrector {
  LinearPredictor predictor;
  double b_u = 0.0;  ///< β Δt² [s²]
  double b_v = 0.0;  ///< γ Δt [s]
  /// u, v, a: the old values in, the new ones out; `solved` = a*.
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

/// The integrator's work vectors (n_dofs each), which a fused step may use as its own: it needs
/// one for the solve's right-hand side and the predictor only where the residual's point terms
/// read it, so it allocates none (at 10⁶ DOFs, 8 B a DOF a vector).
struct FusedStepWork {
  Vector& u_predicted;
  Vector& v_predicted;
  const Vector& zero;  ///< all zeros: the acceleration argument of the residual
  Vector& rhs;
};

/// One step of Newmark-β or Wilson-θ as a system's fused passes take it.
struct FusedStep {
  double t = 0.0;  ///< evaluation time t* of the residual and the solve [s]
  EffectiveCoefficients c;
  LinearPredictor predictor;
  std::variant<NewmarkCorrector, WilsonCorrector> corrector;
};

}  // namespace vbi
