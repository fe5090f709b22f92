#pragma once
// Test vehicles shared by the vehicle and coupling tests (test support only).
#include "vbi/vehicle/vehicle.hpp"

namespace vbi::test {

/// A three-axle rigid truck with nothing symmetric about it (20 t body, a steer axle and a tandem),
/// every tyre with damping c_t [N s/m].
inline VehicleSpec three_axle_truck(double tyre_damping) {
  VehicleSpec spec;
  spec.body_mass = 20000;
  spec.body_pitch_inertia = 120000;
  spec.axles = {{3.0, 700, 4e5, 1e4, 1.75e6, tyre_damping},
                {-1.0, 1100, 1e6, 2e4, 3.5e6, tyre_damping},
                {-2.3, 1100, 1e6, 2e4, 3.5e6, tyre_damping}};
  return spec;
}

}  // namespace vbi::test
