#include "vbi/time/integrator.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

void consistent_acceleration(SecondOrderSystem& system, State& state, Vector& work) {
  const Index n = system.n_dofs();
  if (state.a.size() != n) state.a = Vector::Zero(n);
  work.setZero(n);
  const Vector zero = Vector::Zero(n);
  system.residual(state.t, state.u, state.v, zero, work);
  if (work.isZero(0.0)) {
    state.a.setZero();
    return;
  }
  system.solve({1.0, 0.0, 0.0}, state.t, work, state.a);
}

void Integrator::initialize(SecondOrderSystem& system, State& state) {
  Vector work;
  consistent_acceleration(system, state, work);
  resume(system, state);
}

void check_finite(const State& state) {
  if (!std::isfinite(state.u.sum() + state.v.sum() + state.a.sum()))
    throw NumericalError("the state is no longer finite");
}

void FiniteCheck::require_finite() const {
  if (!all_finite()) throw NumericalError("the state is no longer finite");
}

}  // namespace vbi
