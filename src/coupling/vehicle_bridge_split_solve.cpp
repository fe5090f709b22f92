// VehicleBridgeSystem's coupled solve in parts (vehicle_residual, begin_split_solve,
// finish_split_solve): the pieces solve() is made of (vehicle_bridge_solve_parts.hpp), for a
// caller that solves with the bridge's matrix in passes of its own and so needs the vehicles'
// residual, the wheels and the wheel block without the bridge's solve between them.

#include "vehicle_bridge_solve_parts.hpp"

namespace vbi {

void VehicleBridgeSystem::vehicle_residual(double t, ConstVectorRef u, ConstVectorRef v,
                                           ConstVectorRef a, VectorRef r_v,
                                           std::vector<BandBridgeSolver::SweepEntry>& deck_loads) {
  // No bridge vector: the loads go to deck_loads.
  if (small_)
    vehicle_residual(*small_, t, u, v, a, r_v, r_v.head(0), &deck_loads);
  else
    vehicle_residual(*large_, t, u, v, a, r_v, r_v.head(0), &deck_loads);
}

void VehicleBridgeSystem::begin_split_solve(const EffectiveCoefficients& c, double t,
                                            ConstVectorRef b_v) {
  split_reduced_ = small_ ? begin_solve(*small_, c, t, b_v) : begin_solve(*large_, c, t, b_v);
  bridge_solver_.factorize(c);
}

const double* VehicleBridgeSystem::finish_split_solve(const EffectiveCoefficients& c, double t,
                                                      ConstVectorRef b_v, ConstVectorRef x0,
                                                      VectorRef x_v) {
  if (small_) return solve_wheels(*small_, c, t, split_reduced_, b_v, x0, x_v).data();
  return solve_wheels(*large_, c, t, split_reduced_, b_v, x0, x_v).data();
}

}  // namespace vbi
