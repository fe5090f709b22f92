#pragma once
/// \file
/// The `solver.*` keys as a typed spec, and the integrator they describe.

#include <memory>
#include <optional>
#include <string>

#include "vbi/time/ida.hpp"
#include "vbi/time/integrator.hpp"

namespace vbi {

struct SolverSpec {
  std::string integrator = "wilson";  ///< wilson, newmark, ida
  double dt = 0.001;                  ///< [s]
  double theta = 1.420815;            ///< Wilson θ
  double newmark_beta = 0.25;
  double newmark_gamma = 0.5;
  IdaOptions ida;
  std::optional<double> end_time;  ///< [s]; empty = when the last axle leaves the bridge
};

/// Throws InputError naming the key (solver.dt ≤ 0, unknown integrator, θ, β, γ, rtol, ...).
void validate(const SolverSpec& spec);

/// The integrator of `spec`. For Newmark variants that are only conditionally stable, checks
/// dt against the limit for `omega_max` [rad/s] and throws InputError("solver.dt") naming it.
std::unique_ptr<Integrator> make_integrator(const SolverSpec& spec, double omega_max);

/// Number of steps to reach `end_time` [s] with step `dt` (the last step reaches or passes it).
long step_count(double end_time, double dt);

}  // namespace vbi
