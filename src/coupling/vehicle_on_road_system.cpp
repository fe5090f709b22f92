#include "vbi/coupling/vehicle_on_road_system.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

VehicleOnRoadSystem::VehicleOnRoadSystem(const Vehicle& vehicle, const RoadProfile& road,
                                         const VehicleMotion& motion)
    : vehicle_(vehicle), road_(road), motion_(motion) {
  if (vehicle_.n_dofs() > max_dofs)
    throw SpecError(ParameterId::vehicle_axle_count, std::to_string(vehicle_.n_axles()) + " axles",
                    "too many axles");
  mass_ = vehicle_.mass();
  damping_ = vehicle_.damping();
  stiffness_ = vehicle_.stiffness();
  suspension_damping_ = vehicle_.suspension_damping();
  suspension_stiffness_ = vehicle_.suspension_stiffness();
}

void VehicleOnRoadSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                   VectorRef r) {
  // lazyProduct: coefficient loops inlined for these few DOFs instead of a matrix-vector kernel
  // call.
  const SmallVector force = mass_.lazyProduct(a) + suspension_damping_.lazyProduct(v) +
                            suspension_stiffness_.lazyProduct(u);
  r = -force;
  const double x_front = motion_.position(t);
  const double speed = motion_.velocity(t);
  for (int i = 0; i < vehicle_.n_axles(); ++i) {
    const Wheel& axle = vehicle_.axle(i);
    const double x = x_front - vehicle_.distance_behind_front(i);
    const Index dof = vehicle_.axle_dof(i);
    const double r_rate = axle.tyre_damping != 0.0 ? speed * road_.slope(x) : 0.0;
    r[dof] -=
        axle.tyre_stiffness * (u[dof] - road_.elevation(x)) + axle.tyre_damping * (v[dof] - r_rate);
  }
}

void VehicleOnRoadSystem::apply(const EffectiveCoefficients& c, double, ConstVectorRef x,
                                VectorRef y) {
  const SmallMatrix effective = c.mass * mass_ + c.damping * damping_ + c.stiffness * stiffness_;
  y = effective.lazyProduct(x);
}

void VehicleOnRoadSystem::solve(const EffectiveCoefficients& c, double, ConstVectorRef b,
                                VectorRef x) {
  if (c != factorized_for_) {
    const SmallMatrix effective = c.mass * mass_ + c.damping * damping_ + c.stiffness * stiffness_;
    inverse_ = effective.partialPivLu().inverse();
    factorized_for_ = c;
  }
  const SmallVector solution = inverse_.lazyProduct(b);
  x = solution;
}

}  // namespace vbi
