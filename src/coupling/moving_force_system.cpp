#include "vbi/coupling/moving_force_system.hpp"

namespace vbi {

MovingForceSystem::MovingForceSystem(const Bridge& bridge, const MovingForce& load)
    : bridge_(bridge), load_(load), bridge_op_(bridge) {}

void MovingForceSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                 VectorRef r) {
  r.setZero();
  bridge_.beam().locate(load_.position(t)).scatter(-load_.force, r);
  bridge_op_.subtract_forces(u, v, a, r);
}

void MovingForceSystem::apply(const EffectiveCoefficients& c, double, ConstVectorRef x,
                              VectorRef y) {
  bridge_op_.apply(c, x, y);
}

void MovingForceSystem::solve(const EffectiveCoefficients& c, double, ConstVectorRef b,
                              VectorRef x) {
  bridge_op_.factorize(c);
  // b and x may be views into other storage; CHOLMOD wants contiguous columns, which Ref<> of a
  // vector guarantees (inner stride 1).
  bridge_op_.solve(b.data(), x.data(), 1);
}

}  // namespace vbi
