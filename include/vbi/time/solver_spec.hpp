#pragma once
/// \file
/// How a crossing is integrated in time: the integrator and its options, the step, the end.

#include <optional>

#include "vbi/time/integrator_registry.hpp"

namespace vbi {

struct SolverSpec {
  IntegratorOptions integrator = WilsonOptions{};
  double dt = 0.001;               ///< time step (IDA: output interval) [s], > 0
  std::optional<double> end_time;  ///< [s]; empty = when the last axle leaves the bridge
};

/// Number of steps to reach `end_time` [s] with step `dt` (the last step reaches or passes it).
long step_count(double end_time, double dt);

}  // namespace vbi
