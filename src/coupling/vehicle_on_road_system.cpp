#include "vbi/coupling/vehicle_on_road_system.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

VehicleOnRoadSystem::VehicleOnRoadSystem(const Vehicle& vehicle, const RoadProfile& road,
                                         const VehicleMotion& motion)
    : VehicleOnRoadSystem(Traffic(vehicle, motion), road) {}

VehicleOnRoadSystem::VehicleOnRoadSystem(const Traffic& traffic, const RoadProfile& road)
    : traffic_(traffic), road_(road) {
  if (traffic_.n_dofs() > max_dofs)
    throw SpecError("vehicle.axle_offsets",
                    std::to_string(traffic_.n_wheels()) + " axles", "too many axles");
  mass_ = traffic_.mass();
  damping_ = traffic_.damping();
  stiffness_ = traffic_.stiffness();
  suspension_damping_ = traffic_.suspension_damping();
  suspension_stiffness_ = traffic_.suspension_stiffness();
}

template <class WheelFunction>
void VehicleOnRoadSystem::for_each_wheel(double t, WheelFunction&& f) const {
  // Each vehicle's position and signed speed once, then its wheels (x_front − sign d: exactly
  // x_front − d forward).
  for (int k = 0; k < traffic_.n_vehicles(); ++k) {
    const double x_front = traffic_.motion(k).position(t);
    const double speed = traffic_.motion(k).velocity(t);  // signed: the convective road rate
    const int last = k + 1 < traffic_.n_vehicles() ? traffic_.first_wheel(k + 1) : traffic_.n_wheels();
    for (int i = traffic_.first_wheel(k); i < last; ++i) {
      const TrafficWheel& axle = traffic_.wheel(i);
      const double x = x_front - axle.sign * axle.behind_front;
      const double r_rate = axle.tyre_damping != 0.0 ? speed * road_.slope(x) : 0.0;
      f(i, axle, road_.elevation(x), r_rate);
    }
  }
}

void VehicleOnRoadSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                   VectorRef r) {
  // lazyProduct: coefficient loops inlined for these few DOFs instead of a matrix-vector kernel
  // call.
  const SmallVector force = mass_.lazyProduct(a) + suspension_damping_.lazyProduct(v) +
                            suspension_stiffness_.lazyProduct(u);
  r = -force;
  for_each_wheel(t, [&](int, const TrafficWheel& axle, double elevation, double r_rate) {
    const Index dof = axle.dof;
    r[dof] -= axle.tyre_stiffness * (u[dof] - elevation) + axle.tyre_damping * (v[dof] - r_rate);
  });
}

void VehicleOnRoadSystem::road_forces(double t, double* g) const {
  for_each_wheel(t, [&](int i, const TrafficWheel& axle, double elevation, double r_rate) {
    g[i] = axle.tyre_stiffness * elevation + axle.tyre_damping * r_rate;
  });
}

void VehicleOnRoadSystem::apply(const EffectiveCoefficients& c, double, ConstVectorRef x,
                                VectorRef y) {
  const SmallMatrix effective = c.mass * mass_ + c.damping * damping_ + c.stiffness * stiffness_;
  y = effective.lazyProduct(x);
}

void VehicleOnRoadSystem::solve(const EffectiveCoefficients& c, double, ConstVectorRef b,
                                VectorRef x) {
  if (c != factorized_for_[active_]) {
    if (keeps_two_) active_ = 1 - active_;  // the other: for c, or the one used longer ago
    if (c != factorized_for_[active_]) {
      const SmallMatrix effective =
          c.mass * mass_ + c.damping * damping_ + c.stiffness * stiffness_;
      inverses_[active_] = effective.partialPivLu().inverse();
      factorized_for_[active_] = c;
    }
  }
  const SmallVector solution = inverses_[active_].lazyProduct(b);
  x = solution;
}

}  // namespace vbi
