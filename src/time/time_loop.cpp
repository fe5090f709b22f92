#include "vbi/time/time_loop.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

void integrate(SecondOrderSystem& system, Integrator& integrator, State& state, double dt,
               long n_steps, Observer& observer) {
  integrator.initialize(system, state);
  observer.observe(state);
  for (long i = 0; i < n_steps; ++i) {
    try {
      integrator.step(system, dt, state);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(integrator.name()) + ": " + e.what(), i + 1, state.t + dt);
    }
    if (!state.u.allFinite() || !state.v.allFinite() || !state.a.allFinite())
      throw NumericalError(integrator.name() + ": the state is no longer finite", state.step, state.t);
    observer.observe(state);
  }
}

}  // namespace vbi
