#include "vbi/time/time_loop.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

void integrate(SecondOrderSystem& system, Integrator& integrator, State& state, double dt,
               long n_steps, Observer& observer) {
  integrator.initialize(system, state);
  observer.observe(state);
  integrate_steps(system, integrator, state, dt, n_steps, observer);
}

void integrate_steps(SecondOrderSystem& system, Integrator& integrator, State& state, double dt,
                     long n_steps, Observer& observer) {
  for (long i = 0; i < n_steps; ++i) {
    try {
      integrator.step(system, dt, state);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(integrator.name()) + ": " + e.what(), state.step + 1,
                           state.t + dt);
    }
    // One pass: a NaN or an infinity anywhere makes the sum non-finite.
    if (!std::isfinite(state.u.sum() + state.v.sum() + state.a.sum()))
      throw NumericalError(integrator.name() + ": the state is no longer finite", state.step,
                           state.t);
    observer.observe(state);
  }
}

}  // namespace vbi
