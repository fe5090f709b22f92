#pragma once
/// \file
/// The approach: the vehicles' travel over the road before any of their wheels can reach the
/// bridge. The bridge is at rest until then and does not act on them, so they are integrated
/// alone on the rigid road (coupling/vehicle_on_road_system.hpp), an affine integrator's steps as
/// one fixed recurrence (coupling/approach_propagator.hpp).
///
/// What it gives depends on the vehicles, their motions, the road, the integrator and its step,
/// and on the bridge only through the number of steps before a wheel can arrive. Crossings that
/// differ only in their bridge therefore drive the same approach: a study drives it once for them
/// (Study::run, the samples of one replicate in cells that differ only in a bridge of the same
/// length) and hands it to each crossing (simulate_crossing), which then observes the same
/// states in the same order as if it had driven the approach itself, and resumes its integrator
/// from the same end state: the same bits. Who shares an approach is the caller's knowledge, not
/// a comparison of inputs here; simulate_crossing checks only that the approach fits it (its
/// steps, the vehicles' DOFs, the states kept).

#include <vector>

#include "vbi/analysis/scenario.hpp"
#include "vbi/coupling/traffic.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/time/solver_spec.hpp"
#include "vbi/time/time_loop.hpp"

namespace vbi {

class Approach {
 public:
  /// Drives `n_steps` steps of `solver.dt` of the vehicles of `traffic` alone over `road`, from
  /// rest in static equilibrium on the road under their wheels (analysis/static_start.hpp). Keeps
  /// every state from `keep_from` [s] on, and any earlier one whose displacement exceeds the
  /// vehicles' growth bounds on the rigid road, which lie at or below those of any coupled system
  /// (coupling/growth_bounds.hpp): a crossing that records from keep_from on, and stops at a state
  /// beyond its own bounds, sees among the kept states every one it needs. Throws NumericalError
  /// (step, time) for a state that is no longer finite.
  Approach(const Traffic& traffic, const RoadProfile& road, const SolverSpec& solver, long n_steps,
           double keep_from);

  long n_steps() const { return n_steps_; }
  Index n_dofs() const { return end_.u.size(); }   ///< the vehicles' (stacked)
  double kept_from() const { return kept_from_; }  ///< [s]
  /// The state after the last step (t, step, u, v and a of the vehicle DOFs).
  const State& end() const { return end_; }
  /// Hands the kept states to `observer`, in the order they were reached (one State object).
  void replay(Observer& observer) const;

 private:
  class Keeper;
  long n_steps_;
  double kept_from_;  ///< [s]
  State end_;
  std::vector<double> kept_values_;  ///< u, v, a of each kept state (3 n_dofs a state)
  std::vector<double> kept_times_;   ///< [s]
  std::vector<long> kept_steps_;
};

/// The steps a crossing of `scenario` that takes `n_steps` steps integrates the vehicles of
/// `traffic` (its own, assembled) alone: until the last step before any evaluation of the system
/// could see a wheel on the bridge. 0 when the integrator cannot resume another system's state
/// (IDA) or the vehicles are too large for VehicleOnRoadSystem: the coupled system then runs from
/// t = 0 (its solve skips the bridge while it is at rest).
long approach_steps(const Scenario& scenario, const Traffic& traffic, long n_steps);

/// The approach of the crossing simulate_crossing(bridge, scenario, road, record_from) drives,
/// driven on its own: for a caller that hands it to several crossings. Throws what that crossing
/// would (SpecError for a start it refuses, NumericalError), PreconditionError for a scenario
/// whose crossing has no approach (moving forces, approach_steps() = 0).
Approach drive_approach(const Scenario& scenario, const RoadProfile& road, double record_from);

}  // namespace vbi
