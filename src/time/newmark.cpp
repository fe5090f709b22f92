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
  u_predicted_ = state.u + dt * state.v + (dt * dt * (0.5 - beta_)) * state.a;
  v_predicted_ = state.v + (dt * (1.0 - gamma_)) * state.a;
  system.residual(t_next, u_predicted_, v_predicted_, zero_, rhs_);
  system.solve({1.0, gamma_ * dt, beta_ * dt * dt}, t_next, rhs_, state.a);
  state.u = u_predicted_ + (beta_ * dt * dt) * state.a;
  state.v = v_predicted_ + (gamma_ * dt) * state.a;
  state.t = t_next;
  ++state.step;
}

}  // namespace vbi
