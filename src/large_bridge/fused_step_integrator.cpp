#include "vbi/large_bridge/fused_step_integrator.hpp"

#include "fused_step.hpp"

namespace vbi {

FusedStepIntegrator::FusedStepIntegrator(const NewmarkOptions& options)
    : newmark_(std::make_unique<Newmark>(options.beta, options.gamma)), plain_(newmark_.get()) {}

FusedStepIntegrator::FusedStepIntegrator(const WilsonOptions& options)
    : wilson_(std::make_unique<WilsonTheta>(options.theta)), plain_(wilson_.get()) {}

FusedStepIntegrator::~FusedStepIntegrator() = default;

bool FusedStepIntegrator::takes_fused_steps(const SecondOrderSystem& system) {
  const auto* coupled = dynamic_cast<const VehicleBridgeSystem*>(&system);
  if (coupled == nullptr) return false;
  const BridgeSolver& solver = coupled->bridge_solver();
  return solver.band() != nullptr && solver.band()->fused_sweeps() &&
         !solver.keeps_dense_inverse();
}

void FusedStepIntegrator::resume(SecondOrderSystem& system, State& state) {
  fused_system_ = takes_fused_steps(system) ? static_cast<VehicleBridgeSystem*>(&system) : nullptr;
  // The fused step's vectors first, where the plain integrator's own would be: the first pass
  // streams them beside the state, and its speed depends on their offsets within their pages
  // (the sweep's loads and stores, docs/theory.md §4.8).
  work_ = fused_system_ ? std::make_unique<FusedStepWorkspace>(*fused_system_) : nullptr;
  plain_->resume(system, state);
}

void FusedStepIntegrator::step(SecondOrderSystem& system, double dt, State& state) {
  if (fused_system_ != nullptr && &system == fused_system_) {
    // The plain integrator's predictor, coefficients and corrector; the system is evaluated at
    // t + h (Newmark: h = Δt, Wilson-θ: h = θΔt), as in their own steps.
    bool fused;
    if (newmark_) {
      const LinearPredictor predictor = newmark_->predictor(dt);
      const EffectiveCoefficients c = newmark_->coefficients(dt);
      fused = take_fused_step(*fused_system_, state.t + predictor.h, c, predictor,
                              NewmarkCorrector{predictor, c.stiffness, c.damping}, *work_, state);
    } else {
      const LinearPredictor predictor = wilson_->predictor(dt);
      fused = take_fused_step(*fused_system_, state.t + predictor.h, wilson_->coefficients(dt),
                              predictor,
                              WilsonCorrector{dt, wilson_->theta(), dt * dt / 6.0, dt / 2.0},
                              *work_, state);
    }
    if (fused) {
      state.t += dt;
      ++state.step;
      ++n_fused_steps_;
      return;
    }
  }
  plain_->step(system, dt, state);
}

}  // namespace vbi
