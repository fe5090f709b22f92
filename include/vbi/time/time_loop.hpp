#pragma once
/// \file
/// The time loop: steps an integrator (which checks that the state stays finite), calls an
/// observer.

#include <string>

#include "vbi/time/integrator.hpp"

namespace vbi {

/// Called with the state at t = 0 and after every step. Recorders must not allocate.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void observe(const State& state) = 0;
};

/// Initialises `integrator` on `system` (consistent acceleration), then takes `n_steps` steps of
/// `dt`. Throws NumericalError naming the step and time at which the state stopped being finite
/// or the integrator failed.
void integrate(SecondOrderSystem& system, Integrator& integrator, State& state, double dt,
               long n_steps, Observer& observer);

/// integrate()'s start: initialises `integrator` on `system` and observes the initial state.
void start_integration(SecondOrderSystem& system, Integrator& integrator, State& state,
                       Observer& observer);

/// The time loop's NumericalError for a state no longer finite after `step` at `t` [s] (shared
/// with loops that step a state their own way, e.g. the approach recurrence).
[[noreturn]] void throw_non_finite_state(const std::string& integrator_name, long step, double t);

/// The time of step 0 of `state` on a grid of step `dt` [s]: t_n = origin + n dt. 0 for a state
/// that started at t = 0 and whose time was computed so (the time loop's rule).
double time_origin(const State& state, double dt);

/// The loop alone: `n_steps` steps of an integrator already initialised (or resumed) on `system`,
/// observing after each. The time after step n is origin + n dt (time_origin), not a sum.
void integrate_steps(SecondOrderSystem& system, Integrator& integrator, State& state, double dt,
                     long n_steps, Observer& observer);

}  // namespace vbi
