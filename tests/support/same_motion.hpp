#pragma once
// Shared check of the variable-speed tests (tests/vehicle/vehicle_motion_test.cpp,
// speed_profile_test.cpp): at time t a coupled system whose vehicle moves at a varying speed is
// the constant-speed system at the same place and speed: the same effective matrix product and
// the same residual, to round-off.

#include <catch2/catch.hpp>

#include "vbi/coupling/vehicle_bridge_system.hpp"

namespace vbi::test {

/// `system` at t against the constant-speed system with the position `x_t` and speed `v_t`,
/// applied to `b` (and to states made from it) with the coefficients `c`.
template <class Bridge, class Vehicle, class Road>
void check_same_as_constant_speed(VehicleBridgeSystem& system, const Bridge& bridge,
                                  const Vehicle& vehicle, const Road& road,
                                  const EffectiveCoefficients& c, double t, double x_t,
                                  double v_t, const Vector& b) {
  VehicleBridgeSystem same(bridge, vehicle, road, VehicleMotion{v_t, x_t - v_t * t, 0.0});
  Vector y(b.size()), y_same(b.size()), r(b.size()), r_same(b.size());
  system.apply(c, t, b, y);
  same.apply(c, t, b, y_same);
  CHECK((y - y_same).norm() <= 1e-12 * y.norm());
  const Vector u = 1e-3 * b, v = 1e-2 * b, acc = b;
  system.residual(t, u, v, acc, r);
  same.residual(t, u, v, acc, r_same);
  CHECK((r - r_same).norm() <= 1e-12 * r.norm());
}

}  // namespace vbi::test
