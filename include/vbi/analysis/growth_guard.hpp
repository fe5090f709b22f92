#pragma once
/// \file
/// The time loop's second check (the first: every value finite): a displacement past the
/// crossing system's bound of any physical response (coupling/growth_bounds.hpp) stops the run
/// with a NumericalError naming the step, the time and the DOF. An unstable step grows
/// geometrically and would reach 1e300 long before it stopped being finite.

#include "vbi/coupling/crossing_system.hpp"
#include "vbi/time/time_loop.hpp"

namespace vbi {

/// Checks each observed state against system.displacement_bounds(), then hands it to `next`.
class GrowthGuard final : public Observer {
 public:
  GrowthGuard(const CrossingSystem& system, Observer& next)
      : system_(system), bounds_(system.displacement_bounds()), next_(next) {}
  /// Throws NumericalError (step, time, DOF, value, bound) for a state past the bounds.
  void observe(const State& state) override;

 private:
  const CrossingSystem& system_;
  const Vector& bounds_;
  Observer& next_;
};

}  // namespace vbi
