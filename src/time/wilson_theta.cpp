#include "vbi/time/wilson_theta.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

double WilsonTheta::stability_limit() { return 0.5 * (1.0 + std::sqrt(3.0)); }

WilsonTheta::WilsonTheta(double theta) : theta_(theta) {
  if (!(theta >= stability_limit() && theta <= largest_theta()))
    throw PreconditionError(
        "WilsonTheta", format_number(theta),
        "Wilson-theta is unconditionally stable only for theta >= (1+sqrt(3))/2 = " +
            format_number(stability_limit()) + " (1.420815 is optimal), and theta <= " +
            format_number(largest_theta()));
}

void WilsonTheta::resume(SecondOrderSystem& system, State& state) {
  (void)state;  // a is taken as given
  const Index n = system.n_dofs();
  u_predicted_.setZero(n);
  v_predicted_.setZero(n);
  zero_.setZero(n);
  rhs_.setZero(n);
  a_theta_.setZero(n);
}

void WilsonTheta::step(SecondOrderSystem& system, double dt, State& state) {
  const double tau = theta_ * dt;
  // Linear acceleration over τ: u(t+τ) = ũ + τ²/6 a(t+τ), v(t+τ) = ṽ + τ/2 a(t+τ).
  // Each update is one pass over its vectors (at 10⁶ DOFs the step streams them from memory).
  // Through restrict pointers: the vectors are distinct, so the compiler may vectorise the loops
  // (the same operations on each entry: the same bits).
  const Index n = state.u.size();
  const LinearPredictor predictor = this->predictor(dt);
  const EffectiveCoefficients c = coefficients(dt);
  const double du = dt * dt / 6.0, dv = dt / 2.0, theta = theta_;
  predict_linear(state, predictor, u_predicted_, v_predicted_);
  system.residual(state.t + tau, u_predicted_, v_predicted_, zero_, rhs_);
  system.solve(c, state.t + tau, rhs_, a_theta_);
  // Back to t + Δt: a is linear over τ; u, v by linear acceleration over Δt.
  // a_theta_ becomes a(t+Δt); u and v are updated in place, using the old a (still in state.a).
  {
    double* __restrict u = state.u.data();
    double* __restrict v = state.v.data();
    const double* __restrict a = state.a.data();
    double* __restrict a_theta = a_theta_.data();
    FiniteCheck check;  // in this pass: the new values are in registers
    for (Index i = 0; i < n; ++i) {
      const double a_old = a[i];
      const double a_new = a_old + (a_theta[i] - a_old) / theta;
      a_theta[i] = a_new;
      const double u_next = u[i] + (dt * v[i] + du * (a_new + 2.0 * a_old));
      const double v_next = v[i] + dv * (a_new + a_old);
      u[i] = u_next;
      v[i] = v_next;
      check.add(u_next);
      check.add(v_next);
      check.add(a_new);
    }
    state.a.swap(a_theta_);
    check.require_finite();
  }
  state.t += dt;
  ++state.step;
}

}  // namespace vbi
