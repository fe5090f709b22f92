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

/// A long rigid vehicle on `n_axles` axles (8 cars × 4 axles is 32): a 30 t-per-4-axles body,
/// axles 1.2–1.4 m apart (uneven, so no two spacings coincide exactly), the centre of mass a little
/// ahead of the middle, every tyre with damping c_t [N s/m]. Above 11 axles it needs the heap
/// storage of VehicleBridgeSystem's dense algebra.
inline VehicleSpec rigid_train(int n_axles, double tyre_damping) {
  VehicleSpec spec;
  spec.body_mass = 7500.0 * n_axles;
  double offset = 0.0;
  for (int i = 0; i < n_axles; ++i) {
    spec.axles.push_back({offset, 700.0 + 10.0 * (i % 5), 4e5 + 1e4 * (i % 3), 1e4, 1.75e6,
                          tyre_damping});
    offset -= 1.2 + 0.2 * ((i * 7) % 5) / 4.0;
  }
  const double centre = 0.48 * spec.axles.back().offset;  // CoG just ahead of the middle
  for (auto& a : spec.axles) a.offset -= centre;
  const double length = spec.axles.front().offset - spec.axles.back().offset;
  spec.body_pitch_inertia = spec.body_mass * length * length / 12.0;
  return spec;
}

}  // namespace vbi::test
