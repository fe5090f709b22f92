#include "vbi/time/time_loop.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

void start_integration(SecondOrderSystem& system, Integrator& integrator, State& state,
                       Observer& observer) {
  integrator.initialize(system, state);
  observer.observe(state);
}

void throw_non_finite_state(const std::string& integrator_name, long step, double t) {
  throw NumericalError(integrator_name + ": the state is no longer finite", step, t);
}

void integrate(SecondOrderSystem& system, Integrator& integrator, State& state, double dt,
               long n_steps, Observer& observer) {
  start_integration(system, integrator, state, observer);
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
    observer.observe(state);
  }
}

}  // namespace vbi
