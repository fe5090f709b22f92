#include "vbi/time/newmark.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

Newmark::Newmark(double beta, double gamma) : beta_(beta), gamma_(gamma) {
  if (!(gamma >= 0.5 && gamma <= 1.0))
    throw PreconditionError("Newmark", "gamma = " + format_number(gamma),
                            "must satisfy 1/2 <= gamma <= 1 (gamma < 1/2 is unstable)");
  if (!(beta >= 0.0 && beta <= 1.0))
    throw PreconditionError("Newmark", "beta = " + format_number(beta),
                            "must satisfy 0 <= beta <= 1");
}

double Newmark::max_stable_step(double omega_max) const {
  if (2.0 * beta_ >= gamma_) return std::numeric_limits<double>::infinity();
  return 1.0 / (std::sqrt(gamma_ / 2.0 - beta_) * omega_max);
}

void Newmark::resume(SecondOrderSystem& system, State& state) {
  (void)state;  // a is taken as given
  const Index n = system.n_dofs();
  u_predicted_.setZero(n);
  v_predicted_.setZero(n);
  zero_.setZero(n);
  rhs_.setZero(n);
}

void Newmark::step(SecondOrderSystem& system, double dt, State& state) {
  const double t_next = state.t + dt;
  // Each update is one pass over its vectors (at 10⁶ DOFs the step streams them from memory).
  // Through restrict pointers: the vectors are distinct, so the compiler may vectorise the loops
  // (the same operations on each entry: the same bits).
  const LinearPredictor predictor = this->predictor(dt);
  const EffectiveCoefficients c = coefficients(dt);
  const double bu = c.stiffness, bv = c.damping;
  predict_linear(state, predictor, u_predicted_, v_predicted_);
  system.residual(t_next, u_predicted_, v_predicted_, zero_, rhs_);
  system.solve(c, t_next, rhs_, state.a);
  correct_linear(u_predicted_, v_predicted_, state.a, bu, bv, state.u, state.v);
  state.t = t_next;
  ++state.step;
}

}  // namespace vbi
