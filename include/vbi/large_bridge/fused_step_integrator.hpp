#pragma once
/// \file
/// Newmark-β or Wilson-θ that takes a large bridge's steps in three passes over the bridge
/// instead of the six of the integrator's own step (predictor, force product, forward and
/// backward sweeps, wheel update, corrector with the finiteness check; docs/theory.md §4.8): the
/// predictor, the force product and the forward sweep in one (BandBridgeSolver::forward_sweep),
/// the backward sweep in another, the wheels' update, the corrector and the finiteness check in a
/// third. It drives VehicleBridgeSystem's coupled solve in parts, with the operations of
/// Newmark's or WilsonTheta's own step in their order, so its states are theirs to rounding
/// (tests/large_bridge/fused_step_test.cpp).
///
/// A step the fused passes do not take is the plain integrator's: on any other system (the
/// vehicles alone on the approach, the approach recurrence's probe) and on a vehicle–bridge
/// system whose bridge solver has no band sweeps (takes_fused_steps), by the plain integrator
/// itself; while the bridge is at rest with no wheel on it, by its passes through the system's
/// residual() and solve() (which then move only the vehicles) with this integrator's work
/// vectors, the same bits. make_large_bridge_integrator (large_bridge_integrator.hpp) decides
/// where the fused step is worth taking.

#include <memory>
#include <string>
#include <vector>

#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"

namespace vbi {

class VehicleBridgeSystem;
struct FusedStepWorkspace;

class FusedStepIntegrator final : public Integrator {
 public:
  /// Preconditions (PreconditionError): those of Newmark and WilsonTheta.
  explicit FusedStepIntegrator(const NewmarkOptions& options);
  explicit FusedStepIntegrator(const WilsonOptions& options);
  ~FusedStepIntegrator() override;

  /// Whether `system` takes fused steps: a VehicleBridgeSystem whose bridge solver is a band one
  /// of half-bandwidth 3 (BridgeSolver::band()) that keeps no dense inverse (a small bridge's
  /// wheel block reads A⁻¹ instead of solving for the wheel columns).
  static bool takes_fused_steps(const SecondOrderSystem& system);

  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  /// The plain integrator's ("newmark", "wilson"): a run's messages and outputs name the method.
  std::string name() const override { return plain_->name(); }
  /// Steps taken through the fused passes so far.
  long n_fused_steps() const { return n_fused_steps_; }

 private:
  std::unique_ptr<Newmark> newmark_;  ///< exactly one of newmark_ and wilson_ is set
  std::unique_ptr<WilsonTheta> wilson_;
  Integrator* plain_;                            ///< the one that is set
  VehicleBridgeSystem* fused_system_ = nullptr;  ///< resume()'s system, if it takes fused steps
  std::unique_ptr<FusedStepWorkspace> work_;     ///< sized for fused_system_ (also its plain steps)
  long n_fused_steps_ = 0;
};

}  // namespace vbi
