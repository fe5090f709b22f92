#include "vbi/coupling/moving_force_system.hpp"

#include <algorithm>

#include "vbi/core/error.hpp"
#include "vbi/coupling/growth_bounds.hpp"
#include "vbi/coupling/traffic.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace vbi {

namespace {
double total_force(const std::vector<MovingForce>& loads) {
  double sum = 0.0;
  for (const MovingForce& l : loads) sum += l.force;
  return sum;
}

std::vector<VehicleMotion> motions_of(const std::vector<MovingForce>& loads) {
  std::vector<VehicleMotion> m;
  for (const MovingForce& l : loads) m.push_back(l.motion());
  return m;
}

std::vector<double> forces_of(const std::vector<MovingForce>& loads) {
  std::vector<double> f;
  for (const MovingForce& l : loads) f.push_back(l.force);
  return f;
}
}  // namespace

MovingForceSystem::MovingForceSystem(const Bridge& bridge, const MovingForce& load)
    : MovingForceSystem(bridge, std::vector<MovingForce>{load}) {}

MovingForceSystem::MovingForceSystem(const Bridge& bridge, const std::vector<MovingForce>& loads)
    : bridge_(bridge),
      loads_(loads),
      motions_(motions_of(loads)),
      forces_(forces_of(loads)),
      // No dense inverse: the solve is one right-hand side a step, through the factor.
      bridge_solver_(make_bridge_solver(bridge, BridgeSolverOptions{{}, 0, {}})),
      bounds_(deck_displacement_bounds(bridge.beam(),
                                       deck_static_scale(bridge.beam(), total_force(loads)))) {
  if (loads_.empty())
    throw PreconditionError("MovingForceSystem", "0 forces", "needs at least one");
}

std::string MovingForceSystem::describe_dof(Index i) const {
  return describe_deck_dof(bridge_.beam(), i);
}

double MovingForceSystem::exit_time() const {
  double t = 0.0;
  for (const VehicleMotion& m : motions_)
    t = std::max(t, member_exit_time(m, 0.0, bridge_.beam().length()));
  return t;
}

double MovingForceSystem::highest_circular_frequency() const {
  return vbi::highest_circular_frequency(bridge_.stiffness(), bridge_.mass());
}

void MovingForceSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                 VectorRef r) {
  r.setZero();
  for (std::size_t k = 0; k < loads_.size(); ++k)
    bridge_.beam().locate(motions_[k].position(t)).scatter(-forces_[k], r);
  bridge_solver_->subtract_forces(u, v, a, r);
}

void MovingForceSystem::apply(const EffectiveCoefficients& c, double, ConstVectorRef x,
                              VectorRef y) {
  bridge_solver_->apply(c, x, y);
}

void MovingForceSystem::solve(const EffectiveCoefficients& c, double, ConstVectorRef b,
                              VectorRef x) {
  bridge_solver_->factorize(c);
  // b and x may be views into other storage; CHOLMOD wants contiguous columns, which Ref<> of a
  // vector guarantees (inner stride 1).
  bridge_solver_->solve(b.data(), x.data(), 1);
}

}  // namespace vbi
