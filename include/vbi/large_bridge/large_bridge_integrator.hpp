#pragma once
/// \file
/// Where the fused step (fused_step_integrator.hpp) is taken: the choice the crossing makes
/// between it and the registry's integrator (time/integrator_registry.hpp).

#include <memory>

#include "vbi/time/integrator_registry.hpp"

namespace vbi {

/// Below this many bridge DOFs the integrators' own passes are as fast or faster: their ~35 MB a
/// step at 10⁵ DOFs stay in a 32 MB last-level cache, where the fused step's extra instructions
/// cost more than the bytes it saves (measured on the project VM, the own passes against the
/// fused step: 0.93–1.10 against 0.97–1.21 ms a step at 10⁵ DOFs, 1.48–1.56 against 1.39–1.46 at 1.5·10⁵, 12.6–12.9 against
/// 9.0–9.2 at 10⁶; benchmarks/README.md, "Large bridges: memory and the time step").
constexpr Index fused_step_min_dofs = 100000;

/// A FusedStepIntegrator for `options` where it pays: Newmark-β or Wilson-θ on a system that
/// takes fused steps (FusedStepIntegrator::takes_fused_steps) with at least fused_step_min_dofs
/// bridge DOFs. Otherwise nullptr (any other integrator, or a smaller bridge):
/// make_integrator(options) is the integrator to use.
std::unique_ptr<Integrator> make_large_bridge_integrator(const IntegratorOptions& options,
                                                         const SecondOrderSystem& system);

}  // namespace vbi
