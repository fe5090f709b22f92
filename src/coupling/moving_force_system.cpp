#include "vbi/coupling/moving_force_system.hpp"

#include "vbi/coupling/growth_bounds.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace vbi {

MovingForceSystem::MovingForceSystem(const Bridge& bridge, const MovingForce& load)
    : bridge_(bridge),
      load_(load),
      bridge_op_(bridge),
      probes_(bridge_probes(bridge.beam())),
      bounds_(deck_displacement_bounds(bridge.beam(),
                                       deck_static_scale(bridge.beam(), load.force))) {}

std::string MovingForceSystem::describe_dof(Index i) const {
  return describe_deck_dof(bridge_.beam(), i);
}

void MovingForceSystem::output_row(const State& state, double* row) const {
  for (const Probe& p : probes_) {
    switch (p.quantity) {
      case ProbeQuantity::time: *row++ = state.t; break;
      case ProbeQuantity::front_position: *row++ = load_.position(state.t); break;
      case ProbeQuantity::bridge_displacement: *row++ = p.location.interpolate(state.u); break;
      case ProbeQuantity::bridge_acceleration: *row++ = p.location.interpolate(state.a); break;
      case ProbeQuantity::dof_displacement: *row++ = state.u[p.dof]; break;
      case ProbeQuantity::dof_acceleration: *row++ = state.a[p.dof]; break;
      case ProbeQuantity::contact_force: *row++ = load_.force; break;
      case ProbeQuantity::road_elevation: *row++ = 0.0; break;
    }
  }
}

double MovingForceSystem::exit_time() const {
  return (bridge_.beam().length() - load_.start) / load_.speed;
}

double MovingForceSystem::highest_circular_frequency() const {
  return vbi::highest_circular_frequency(bridge_.stiffness(), bridge_.mass());
}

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
