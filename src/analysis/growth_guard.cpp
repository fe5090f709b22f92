#include "vbi/analysis/growth_guard.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

void GrowthGuard::observe(const State& state) {
  if ((state.u.array().abs() > bounds_.array()).any()) {
    Index worst = 0;
    (state.u.array().abs() / bounds_.array()).maxCoeff(&worst);
    throw NumericalError(
        "the state grew past any physical response: " + system_.describe_dof(worst) + " = " +
            format_number(state.u[worst]) + " exceeds " + format_number(bounds_[worst]) +
            " (1000 times the static or road scale): the step is unstable for this system "
            "(reduce the time step or use an unconditionally stable integrator)",
        state.step, state.t);
  }
  next_.observe(state);
}

}  // namespace vbi
