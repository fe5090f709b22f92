#include "vbi/analysis/static_start.hpp"

namespace vbi {

void set_static_start(SecondOrderSystem& system, double t, State& state) {
  const Index n = system.n_dofs();
  state.t = t;
  state.u.setZero(n);
  state.v.setZero(n);
  state.a.setZero(n);
  // The system is linear: r(t, u, 0, 0) = f(t) − K(t) u, so u = K(t)⁻¹ r(t, 0, 0, 0).
  Vector r(n), du(n);
  system.residual(t, state.u, state.v, state.a, r);
  if (r.isZero(0.0)) return;  // at rest on a flat road: nothing to solve (and no factorisation)
  const EffectiveCoefficients statics{0.0, 0.0, 1.0};
  system.solve(statics, t, r, state.u);
  // One refinement step recovers the digits the solve lost (the stiffness matrix spans the tyre
  // and the deck scales).
  system.residual(t, state.u, state.v, state.a, r);
  system.solve(statics, t, r, du);
  state.u += du;
}

}  // namespace vbi
