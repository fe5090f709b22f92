#include "vbi/time/wilson_theta.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

double WilsonTheta::stability_limit() { return 0.5 * (1.0 + std::sqrt(3.0)); }

WilsonTheta::WilsonTheta(double theta) : theta_(theta) {
  if (!(theta >= stability_limit()) || !std::isfinite(theta))
    throw PreconditionError(
        "WilsonTheta", format_number(theta),
        "Wilson-theta is unconditionally stable only for theta >= (1+sqrt(3))/2 = " +
            format_number(stability_limit()) + " (1.420815 is optimal)");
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
  u_predicted_ = state.u + tau * state.v + (tau * tau / 3.0) * state.a;
  v_predicted_ = state.v + (tau / 2.0) * state.a;
  system.residual(state.t + tau, u_predicted_, v_predicted_, zero_, rhs_);
  system.solve({1.0, tau / 2.0, tau * tau / 6.0}, state.t + tau, rhs_, a_theta_);
  // Back to t + Δt: a is linear over τ; u, v by linear acceleration over Δt.
  // a_theta_ becomes a(t+Δt); u and v are updated in place, using the old a (still in state.a).
  a_theta_ = state.a + (a_theta_ - state.a) / theta_;
  state.u += dt * state.v + (dt * dt / 6.0) * (a_theta_ + 2.0 * state.a);
  state.v += (dt / 2.0) * (a_theta_ + state.a);
  state.a.swap(a_theta_);
  state.t += dt;
  ++state.step;
}

}  // namespace vbi
