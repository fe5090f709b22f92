#pragma once
/// \file
/// The state a crossing starts from: the system at rest in static equilibrium at t = 0 on the
/// road (and, for a vehicle already on the bridge, on the deflected bridge). docs/theory.md §0 (Initial state).

#include "vbi/time/integrator.hpp"

namespace vbi {

/// Sets state.u so that the system's residual at (t, u, 0, 0) vanishes, with v = a = 0: the
/// static equilibrium K(t) u = f(t), solved with the system's own solver (coefficients 0, 0, 1)
/// and one step of iterative refinement. A system whose residual at rest is exactly zero (a
/// vehicle on a smooth road before the bridge) keeps u = 0 exactly, without a solve.
/// Allocates (once per crossing, before the time loop). For a vehicle already on the bridge the
/// solve factorises the bridge's stiffness (one more factorisation; with the integrator's own
/// start-up solve for the consistent acceleration, M, a Wilson run reports 3 instead of 1, and a
/// study's shared operator is refactorised for each such crossing). A start off the bridge
/// costs none: the bridge rows are zero and the solve skips the bridge.
void set_static_start(SecondOrderSystem& system, double t, State& state);

}  // namespace vbi
