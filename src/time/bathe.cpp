#include "vbi/time/bathe.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

BatheComposite::BatheComposite(double gamma) : gamma_(gamma) {
  if (!(gamma > 0.0 && gamma < 1.0))
    throw PreconditionError("BatheComposite", "gamma = " + format_number(gamma),
                            "must satisfy 0 < gamma < 1 (the first sub-step's fraction of dt)");
}

void BatheComposite::resume(SecondOrderSystem& system, State& state) {
  (void)state;  // a is taken as given
  const Index n = system.n_dofs();
  u_predicted_.setZero(n);
  v_predicted_.setZero(n);
  zero_.setZero(n);
  rhs_.setZero(n);
  a_between_.setZero(n);
  system.keep_coefficient_sets(2);
}

void BatheComposite::step(SecondOrderSystem& system, double dt, State& state) {
  // Each update is one pass over its vectors, through restrict pointers (the vectors are
  // distinct, so the compiler may vectorise the loops; the same operations on each entry give the
  // same bits).
  const Index n = state.u.size();
  const double t_between = state.t + gamma_ * dt, t_next = state.t + dt;
  // 1. The trapezoidal rule over h = γΔt: ũ = u + h v + h²/4 a, ṽ = v + h/2 a, then
  //    u_{n+γ} = ũ + (h/2)² a_{n+γ}, v_{n+γ} = ṽ + (h/2) a_{n+γ}.
  const EffectiveCoefficients first = first_coefficients(dt);
  const LinearPredictor trapezoidal{gamma_ * dt, first.stiffness, first.damping};
  predict_linear(state, trapezoidal, u_predicted_, v_predicted_);
  system.residual(t_between, u_predicted_, v_predicted_, zero_, rhs_);
  system.solve(first, t_between, rhs_, a_between_);
  // 2. The three-point backward formula, in the acceleration form of a Newmark corrector:
  //    v_{n+1} = v̂ + h a_{n+1}, u_{n+1} = û + h² a_{n+1} (h = 1/c₃), with
  //    v̂ = q v_{n+γ} − p v_n, û = q u_{n+γ} − p u_n + h v̂, p = c₁/c₃, q = −c₂/c₃ (q − p = 1).
  //    The first sub-step's corrector and this predictor are one pass.
  const EffectiveCoefficients second = second_coefficients(dt);
  const double h = second.damping;
  const double q = 1.0 / (gamma_ * (2.0 - gamma_)), p = (1.0 - gamma_) * (1.0 - gamma_) * q;
  {
    const double bu = first.stiffness, bv = first.damping;
    const double* __restrict u = state.u.data();
    const double* __restrict v = state.v.data();
    const double* __restrict a_between = a_between_.data();
    double* __restrict u_predicted = u_predicted_.data();
    double* __restrict v_predicted = v_predicted_.data();
    for (Index i = 0; i < n; ++i) {
      const double u_between = u_predicted[i] + bu * a_between[i];
      const double v_between = v_predicted[i] + bv * a_between[i];
      const double v_hat = q * v_between - p * v[i];
      v_predicted[i] = v_hat;
      u_predicted[i] = q * u_between - p * u[i] + h * v_hat;
    }
  }
  system.residual(t_next, u_predicted_, v_predicted_, zero_, rhs_);
  system.solve(second, t_next, rhs_, a_between_);
  correct_linear(u_predicted_, v_predicted_, a_between_, second.stiffness, h, state.u, state.v);
  state.a.swap(a_between_);
  state.t = t_next;
  ++state.step;
}

}  // namespace vbi
