#include "vbi/coupling/vehicle_on_road_system.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

VehicleOnRoadSystem::VehicleOnRoadSystem(const Vehicle& vehicle, const RoadProfile& road,
                                         const VehicleMotion& motion)
    : VehicleOnRoadSystem(Traffic(vehicle, motion), road) {}

VehicleOnRoadSystem::VehicleOnRoadSystem(const Traffic& traffic, const RoadProfile& road)
    : traffic_(traffic), road_(road) {
  if (traffic_.n_dofs() > max_dofs)
    throw SpecError(ParameterId::vehicle_axle_count,
                    std::to_string(traffic_.n_wheels()) + " axles", "too many axles");
  mass_ = traffic_.mass();
  damping_ = traffic_.damping();
  stiffness_ = traffic_.stiffness();
  suspension_damping_ = traffic_.suspension_damping();
  suspension_stiffness_ = traffic_.suspension_stiffness();
}

void VehicleOnRoadSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                   VectorRef r) {
  // lazyProduct: coefficient loops inlined for these few DOFs instead of a matrix-vector kernel
  // call.
  const SmallVector force = mass_.lazyProduct(a) + suspension_damping_.lazyProduct(v) +
                            suspension_stiffness_.lazyProduct(u);
  r = -force;
  for (int i = 0; i < traffic_.n_wheels(); ++i) {
    const TrafficWheel& axle = traffic_.wheel(i);
    const double x = traffic_.wheel_position(i, t);
    const double speed = traffic_.wheel_velocity(i, t);  // signed: the convective road rate
    const Index dof = axle.dof;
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
