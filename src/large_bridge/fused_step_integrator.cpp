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
  return solver.band() != nullptr && solver.band()->fused_sweeps() && !solver.keeps_dense_inverse();
}

void FusedStepIntegrator::resume(SecondOrderSystem& system, State& state) {
  fused_system_ = takes_fused_steps(system) ? static_cast<VehicleBridgeSystem*>(&system) : nullptr;
  // On a system that takes fused steps, the work space serves the plain steps too: one set of
  // vectors (at 10⁶ DOFs four vectors are 32 MB), where Newmark's own would be (the first pass
  // streams them beside the state, and its speed depends on their offsets within their pages,
  // docs/theory.md §4.8).
  if (fused_system_ != nullptr)
    work_ = std::make_unique<FusedStepWorkspace>(*fused_system_);
  else
    plain_->resume(system, state);
}

void FusedStepIntegrator::step(SecondOrderSystem& system, double dt, State& state) {
  if (fused_system_ == nullptr || &system != fused_system_) {
    plain_->step(system, dt, state);
    return;
  }
  // The plain integrator's predictor, coefficients and corrector; the system is evaluated at
  // t + h (Newmark: h = Δt, Wilson-θ: h = θΔt), as in their own steps.
  const auto take = [&](const LinearPredictor& predictor, const EffectiveCoefficients& c,
                        const auto& corrector) {
    const double t = state.t + predictor.h;
    if (take_fused_step(*fused_system_, t, c, predictor, corrector, *work_, state))
      ++n_fused_steps_;
    else
      take_plain_step(*fused_system_, t, c, predictor, corrector, *work_, state);
  };
  if (newmark_) {
    const LinearPredictor predictor = newmark_->predictor(dt);
    const EffectiveCoefficients c = newmark_->coefficients(dt);
    take(predictor, c, NewmarkCorrector{predictor, c.stiffness, c.damping});
  } else {
    take(wilson_->predictor(dt), wilson_->coefficients(dt),
         WilsonCorrector{dt, wilson_->theta(), dt * dt / 6.0, dt / 2.0});
  }
  state.t += dt;
  ++state.step;
}

}  // namespace vbi
