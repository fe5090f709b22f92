#pragma once
/// \file
/// The time integrators vbi offers, as typed options, and what the crossing code needs to know
/// about each (its traits) without asking for its name.
///
/// Adding an integrator: its class and options struct (time/), one alternative in
/// IntegratorOptions and one entry in integrator_registry() (src/time/integrator_registry.cpp),
/// and its option keys in solver_keys.cpp.

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "vbi/time/bathe.hpp"
#include "vbi/time/central_difference.hpp"
#include "vbi/time/generalized_alpha.hpp"
#include "vbi/time/hht_alpha.hpp"
#include "vbi/time/ida.hpp"
#include "vbi/time/integrator.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"

namespace vbi {

/// Alternative i is registry entry i (new ones go at the end: the index is the entry).
using IntegratorOptions =
    std::variant<WilsonOptions, NewmarkOptions, IdaOptions, GeneralizedAlphaOptions, HhtOptions,
                 BatheOptions, CentralDifferenceOptions>;

/// What the crossing code asks of an integrator.
struct IntegratorTraits {
  /// It can take over a state integrated by another system (the vehicle alone on the approach
  /// road) and go on without a restart. IDA cannot: its BDF history would be lost.
  bool can_resume = false;
  /// How far past t_n a step evaluates the system, at most, in steps: θ for Wilson (t_n + θΔt),
  /// 1 − α_f for generalized-α and HHT-α, 1 for Newmark, Bathe, the central difference and IDA's
  /// output interval. The road must reach that far, and the approach ends before any evaluation
  /// sees an axle on the bridge.
  double evaluation_lead = 1.0;
  /// Stable for any step on a linear system (else the step is checked against
  /// max_stable_step for the system's highest mode).
  bool unconditionally_stable = true;
  /// A step is an affine map of the state (u, v, a) alone and of the system's residual evaluated
  /// once, at t_n + evaluation_lead Δt, with constant effective coefficients (Wilson-θ, Newmark,
  /// generalized-α, HHT-α, the central difference; not Bathe's two sub-steps): on a linear
  /// time-invariant system it is then a fixed recurrence (ApproachPropagator).
  bool affine_step = false;
};

struct IntegratorEntry {
  std::string name;            ///< solver.integrator value
  std::string description;     ///< one line for --help
  IntegratorOptions defaults;  ///< the alternative and its default options
};

/// Every integrator, in help order.
const std::vector<IntegratorEntry>& integrator_registry();

/// The registry name of the alternative held by `options`.
const std::string& integrator_name(const IntegratorOptions& options);

IntegratorTraits integrator_traits(const IntegratorOptions& options);

/// The largest stable step for a system whose highest circular frequency is omega_max [rad/s]
/// (+infinity when unconditionally stable) [s].
double max_stable_step(const IntegratorOptions& options, double omega_max);

/// Why a step is limited, for a conditionally stable integrator ("is explicit: stable only for
/// omega_max dt <= 2"), for the refusal of a step above max_stable_step; empty otherwise.
std::string stability_condition(const IntegratorOptions& options);

/// A new integrator with these options.
std::unique_ptr<Integrator> make_integrator(const IntegratorOptions& options);

}  // namespace vbi
