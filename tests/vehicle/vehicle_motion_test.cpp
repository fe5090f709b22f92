// Constant acceleration or braking (vehicle.acceleration, docs/theory.md §0): the motion's
// position, speed and arrival times by hand; a braking vehicle that stops on the bridge is
// refused naming the key; the coupled solve with the current speed in the convective terms.
#include "vbi/vehicle/vehicle_motion.hpp"

#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "../support/same_motion.hpp"
#include "../support/vehicles.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

TEST_CASE("vehicle motion: position, speed and arrival times of a constant acceleration",
          "[vehicle]") {
  const VehicleMotion constant{20.0, -5.0, 0.0};
  CHECK(constant.position(0.75) == -5.0 + 20.0 * 0.75);
  CHECK(constant.time_at(10.0) == 15.0 / 20.0);
  CHECK(std::isinf(constant.stop_time()));
  const VehicleMotion braking{20.0, 0.0, -10.0};  // x = 20 t − 5 t²: 15 m at t = 1 s, stops at 2 s
  CHECK(braking.position(1.0) == Approx(15.0).epsilon(1e-15));
  CHECK(braking.velocity(1.0) == Approx(10.0).epsilon(1e-15));
  CHECK(braking.time_at(15.0) == Approx(1.0).epsilon(1e-15));
  CHECK(braking.stop_time() == 2.0);
  CHECK(std::isinf(braking.time_at(20.0 + 1e-9)));  // it stops at 20 m
  const VehicleMotion accelerating{20.0, 0.0, 8.0};  // 15 = 20 t + 4 t²
  CHECK(accelerating.time_at(15.0) == Approx((std::sqrt(640.0) - 20.0) / 8.0).epsilon(1e-15));
  // Small a: no cancellation (the root is t = d/v0 to first order).
  const VehicleMotion creeping{20.0, 0.0, 1e-12};
  CHECK(creeping.time_at(15.0) == Approx(0.75).epsilon(1e-12));
}

TEST_CASE("vehicle motion: a braking vehicle that stops before leaving is refused", "[vehicle]") {
  Scenario s;  // half car, 15 m bridge: the rear axle leaves when the front is at 20.5 m
  s.motion = VehicleMotion{20.0, 0.0, -9.0};  // stops after 22.2 m: leaves
  CHECK(crossing_end_time(s) == Approx(s.motion.time_at(20.5)).epsilon(1e-15));
  s.motion.acceleration = -10.0;  // stops after 20 m, before 20.5 m
  try {
    crossing_end_time(s);
    FAIL("no exception");
  } catch (const SpecError& e) {
    CHECK(e.key() == "vehicle.acceleration");
  }
  s.motion.acceleration = -9.0;
  s.solver.end_time = 3.0;  // beyond the stop at 2.22 s
  CHECK_THROWS_AS(simulate_crossing(s), SpecError);
}

TEST_CASE("vehicle motion: the coupled solve with the current speed in the convective terms",
          "[vehicle]") {
  // The condensed solve against the assembled matrix while braking, with tyre damping (the
  // convective terms are the only place the speed enters).
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const SmoothRoad road;
  const Vehicle vehicle(test::three_axle_truck(5e3));
  VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -6.0, -6.0});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const EffectiveCoefficients c{1.0, 0.0005, 1.6e-7};
  for (const double t : {0.5, 0.9, 1.3}) {
    Vector b(system.n_dofs()), x(system.n_dofs());
    for (Index i = 0; i < b.size(); ++i) b[i] = uniform(rng);
    system.solve(c, t, b, x);
    const SparseMatrix a = system.assemble_effective_matrix(c, t);
    Eigen::SparseLU<SparseMatrix> lu(a);
    const Vector x_lu = lu.solve(b);
    CHECK((x - x_lu).norm() <= 1e-10 * x_lu.norm());
    CHECK(system.axle_position(0, t) == Approx(-6.0 + 20.0 * t - 3.0 * t * t).epsilon(1e-15));
    // At t the braking system is the constant-speed system at the same place and speed: the
    // same matrix and the same forces.
    const double v_t = 20.0 - 6.0 * t, x_t = -6.0 + 20.0 * t - 3.0 * t * t;
    vbi::test::check_same_as_constant_speed(system, bridge, vehicle, road, c, t, x_t, v_t, b);
  }
}
