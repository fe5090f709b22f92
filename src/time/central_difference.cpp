#include "vbi/time/central_difference.hpp"

namespace vbi {

void CentralDifference::resume(SecondOrderSystem& system, State& state) {
  (void)state;  // a is taken as given
  const Index n = system.n_dofs();
  u_next_.setZero(n);
  v_predicted_.setZero(n);
  zero_.setZero(n);
  rhs_.setZero(n);
  a_next_.setZero(n);
}

void CentralDifference::step(SecondOrderSystem& system, double dt, State& state) {
  const double t_next = state.t + dt;
  // The new displacement is the predictor itself; the residual at (u_{n+1}, ṽ, 0) and the
  // solve with M + Δt/2 C give a_{n+1}, and v_{n+1} = ṽ + Δt/2 a_{n+1}. Each update is one pass,
  // through restrict pointers (the vectors are distinct: the compiler may vectorise).
  const Index n = state.u.size();
  predict_linear(state, predictor(dt), u_next_, v_predicted_);
  system.residual(t_next, u_next_, v_predicted_, zero_, rhs_);
  system.solve(coefficients(dt), t_next, rhs_, a_next_);
  {
    const double half_dt = 0.5 * dt;
    const double* __restrict v_predicted = v_predicted_.data();
    const double* __restrict a_next = a_next_.data();
    const double* __restrict u_next = u_next_.data();
    double* __restrict v = state.v.data();
    FiniteCheck check;  // in this pass: the new values are in registers
    for (Index i = 0; i < n; ++i) {
      const double v_next = v_predicted[i] + half_dt * a_next[i];
      v[i] = v_next;
      check.add(u_next[i]);
      check.add(v_next);
      check.add(a_next[i]);
    }
    state.u.swap(u_next_);
    state.a.swap(a_next_);
    check.require_finite();
  }
  state.t = t_next;
  ++state.step;
}

}  // namespace vbi
