#pragma once
/// \file
/// A second-order system that is a load or vehicle crossing the bridge: it also knows how long
/// the crossing takes, what it counted, and the bounds that tell an unstable step from a
/// response. What it records is a recorder's (recording/crossing_recorder.hpp), which reads the
/// system's state through its const accessors.

#include <string>

#include "vbi/time/integrator.hpp"

namespace vbi {

/// What a crossing system counts while it runs.
struct SystemCounters {
  long n_factorizations = 0;       ///< numeric factorisations of the bridge's effective matrix
  long n_vehicle_only_solves = 0;  ///< coupled solves that skipped the bridge (it was at rest)
};

class CrossingSystem : public SecondOrderSystem {
 public:
  /// Time at which the last axle leaves the bridge [s] (`solver.end = exit`).
  virtual double exit_time() const = 0;
  virtual SystemCounters counters() const = 0;
  /// An upper bound of the coupled system's highest circular frequency, for the stability limit
  /// of conditionally stable integrators [rad/s]: bridge, vehicle and tyres together.
  virtual double highest_circular_frequency() const = 0;
  /// Per DOF, a magnitude no physical state of this crossing reaches (about 1000 times the static
  /// response or the road's amplitude, whichever is larger) [m or rad]: a state beyond it has
  /// grown numerically (an unstable step) even while it is still finite.
  virtual const Vector& displacement_bounds() const = 0;
  /// What DOF i is, for messages ("bridge DOF 7 (deflection at x = 5.25 m)", "axle 2").
  virtual std::string describe_dof(Index i) const = 0;
};

}  // namespace vbi
