#pragma once
// The fused step's passes over a VehicleBridgeSystem (fused_step.cpp), for FusedStepIntegrator.

#include <vector>

#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/large_bridge/step_correctors.hpp"

namespace vbi {

/// The fused step's work space for one system, sized once (no allocation in the time loop): the
/// solve's right-hand side and the predictor where the residual's wheel terms read it (n_dofs
/// each: at 10⁶ DOFs 8 MB a vector; the plain steps use the same), the sweeps' entries and
/// columns.
struct FusedStepWorkspace {
  explicit FusedStepWorkspace(const VehicleBridgeSystem& system);
  Vector u_predicted, v_predicted;
  Vector zero;  ///< all zeros: the acceleration argument of the residual
  Vector rhs;
  std::vector<BandBridgeSolver::SweepEntry> sweep_entries;  ///< the deck loads and wheel columns
  std::vector<BandBridgeSolver::SweepEntry> group_entries;  ///< those of one sweep's columns
  std::vector<BandBridgeSolver::SweepColumn> sweep_columns;
  std::vector<const double*> wheel_columns;  ///< A⁻¹ N_j of the wheels on
};

/// One whole step of the rule of `corrector` (predictor, effective coefficients c, evaluation
/// time t [s]) on `system`: u, v, a of `state` become those of the next step (t and step are left
/// to the caller), and every new value is checked finite (NumericalError). Returns false, with
/// nothing changed, for a bridge at rest with no wheel on it at t. `system` must take fused steps
/// (FusedStepIntegrator::takes_fused_steps).
template <class Corrector>
bool take_fused_step(VehicleBridgeSystem& system, double t, const EffectiveCoefficients& c,
                     const LinearPredictor& predictor, const Corrector& corrector,
                     FusedStepWorkspace& work, State& state);

/// The same step through the system's residual() and solve() and the corrector entry by entry:
/// the plain integrator's passes in their order (the same bits as Newmark::step and
/// WilsonTheta::step), with the work space's vectors, for a step take_fused_step() does not take.
template <class Corrector>
void take_plain_step(VehicleBridgeSystem& system, double t, const EffectiveCoefficients& c,
                     const LinearPredictor& predictor, const Corrector& corrector,
                     FusedStepWorkspace& work, State& state);

}  // namespace vbi
