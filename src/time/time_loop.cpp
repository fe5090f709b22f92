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
  // t_n = origin + n dt, computed, never accumulated (t += dt drifts: 2.1729999999998717 after
  // 2 173 steps of 1 ms), so that the time of a step, and every position computed from it, is the
  // same whatever the path to that step; origin is 0 for a run that starts at t = 0.
  const double origin = time_origin(state, dt);
  for (long i = 0; i < n_steps; ++i) {
    try {
      integrator.step(system, dt, state);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(integrator.name()) + ": " + e.what(), state.step + 1,
                           origin + static_cast<double>(state.step + 1) * dt);
    }
    state.t = origin + static_cast<double>(state.step) * dt;
    observer.observe(state);
  }
}

double time_origin(const State& state, double dt) {
  return state.t - static_cast<double>(state.step) * dt;
}

}  // namespace vbi
