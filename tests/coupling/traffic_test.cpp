// Several vehicles at once (coupling/traffic.hpp): the motion of a vehicle driving backward or
// starting late, the wheel table and its block-diagonal matrices, and the coupled system of two
// vehicles (one backward) against the monolithic coupled matrix.
#include "vbi/coupling/traffic.hpp"

#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <algorithm>
#include <random>

#include "../support/vehicles.hpp"
#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/coupling/vehicle_on_road_system.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;
using vbi::test::three_axle_truck;

TEST_CASE("motion: backward, a start time, and the times at which the front axle is at x",
          "[traffic]") {
  VehicleMotion m{20.0, 40.0, -2.0};
  m.direction = Direction::backward;
  m.start_time = 0.5;
  // Standing at x0 until t0, with v = a = 0.
  CHECK(m.position(0.0) == 40.0);
  CHECK(m.position(0.5) == 40.0);
  CHECK(m.velocity(0.2) == 0.0);
  CHECK(m.acceleration_at(0.2) == 0.0);
  // Then x0 − (v0 τ + a τ²/2), signed velocity and acceleration.
  const double tau = 1.5;
  CHECK(m.position(0.5 + tau) == Approx(40.0 - (20.0 * tau - 1.0 * tau * tau)).epsilon(1e-15));
  CHECK(m.velocity(0.5 + tau) == Approx(-(20.0 - 2.0 * tau)).epsilon(1e-15));
  CHECK(m.acceleration_at(0.5 + tau) == 2.0);
  // time_at: 0 for x behind it (x >= x0 backward), t0 + the travel time ahead.
  CHECK(m.time_at(41.0) == 0.0);
  CHECK(m.time_at(40.0 - (20.0 * tau - tau * tau)) == Approx(0.5 + tau).epsilon(1e-14));
  CHECK(m.stop_time() == Approx(0.5 + 10.0).epsilon(1e-15));
  // Forward from t0 = 0: exactly the old formula.
  const VehicleMotion f{20.0, -3.0, 1.5};
  for (double t : {0.0, 0.37, 1.2})
    CHECK(f.position(t) == -3.0 + (20.0 + 0.5 * 1.5 * t) * t);
  CHECK(f.velocity(0.37) == 20.0 + 1.5 * 0.37);
}

TEST_CASE("traffic: the wheel table, block-diagonal matrices, entry and exit", "[traffic]") {
  const Vehicle truck(three_axle_truck(0.0));
  const Vehicle half(find_vehicle_preset("half_car")->spec);
  VehicleMotion back{25.0, 30.0};
  back.direction = Direction::backward;
  const Traffic traffic({{&truck, VehicleMotion{20.0, -10.0}}, {&half, back}});
  REQUIRE(traffic.n_vehicles() == 2);
  REQUIRE(traffic.n_wheels() == 5);
  CHECK(traffic.n_dofs() == truck.n_dofs() + half.n_dofs());
  CHECK(traffic.first_dof(1) == truck.n_dofs());
  CHECK(traffic.first_wheel(1) == 3);
  // The truck's rear axle trails at smaller x, the backward car's at larger x.
  CHECK(traffic.wheel_position(2, 0.0) == -10.0 - 5.3);
  CHECK(traffic.wheel_position(4, 0.0) == Approx(30.0 + 5.5));
  CHECK(traffic.wheel(4).dof == truck.n_dofs() + half.axle_dof(1));
  CHECK(traffic.wheel_velocity(3, 1.0) == -25.0);
  const Matrix m = traffic.mass();
  CHECK(m.topLeftCorner(truck.n_dofs(), truck.n_dofs()) == truck.mass());
  CHECK(m.bottomRightCorner(half.n_dofs(), half.n_dofs()) == half.mass());
  CHECK(m.topRightCorner(truck.n_dofs(), half.n_dofs()).isZero(0.0));
  // The truck's front axle reaches x = 0 at 0.5 s; the car's at x = 15 at 0.6 s. The truck's
  // rear leaves at (15 + 5.3 + 10)/20 s, the car's at (30 + 5.5)/25 s.
  CHECK(traffic.entry_time(15.0) == Approx(0.5));
  CHECK(traffic.exit_time(15.0) == Approx(std::max(30.3 / 20.0, 35.5 / 25.0)));
}

TEST_CASE("two vehicles, one backward: condensed solve equals a monolithic SparseLU solve",
          "[traffic]") {
  BeamSpec spec;
  spec.elements_per_span = 20;
  spec.span_lengths = {20.0};
  const Bridge bridge(spec, RayleighSpec{});
  const SmoothRoad road;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const double ct : {0.0, 5e3}) {
    const Vehicle truck(three_axle_truck(ct));
    VehicleSpec car_spec = find_vehicle_preset("half_car")->spec;
    for (Axle& a : car_spec.axles) a.tyre_damping = ct;
    const Vehicle car(car_spec);
    VehicleMotion back{25.0, 26.0};
    back.direction = Direction::backward;
    back.start_time = 0.1;
    VehicleBridgeSystem system(bridge, Traffic({{&truck, VehicleMotion{20.0, -3.0}}, {&car, back}}),
                               road);
    const Index n = system.n_dofs();
    // Both off, one on, both on (meeting), one leaving.
    for (const double t : {0.0, 0.2, 0.45, 0.6, 0.9, 1.2}) {
      for (const EffectiveCoefficients c :
           {EffectiveCoefficients{1.0, 0.0005, 1.6e-7}, EffectiveCoefficients{4e6, 2e3, 1.0}}) {
        Vector b(n);
        for (Index i = 0; i < n; ++i) b[i] = uniform(rng);
        Vector x(n);
        system.solve(c, t, b, x);
        const SparseMatrix a = system.assemble_effective_matrix(c, t);
        Eigen::SparseLU<SparseMatrix> lu(a);
        REQUIRE(lu.info() == Eigen::Success);
        const Vector x_lu = lu.solve(b);
        INFO("t " << t << " c_t " << ct << " cm " << c.mass);
        CHECK((x - x_lu).norm() <= 1e-10 * x_lu.norm());
        Vector y(n);
        system.apply(c, t, x, y);
        CHECK((y - a * x).norm() <= 1e-10 * (a * x).norm());
      }
    }
    // The residual is f − (M a + C v + K u) of the assembled matrices (the signed speed in the
    // convective terms of the backward car).
    const double t = 0.55;
    const Vector zero = Vector::Zero(n);
    Vector f(n), r(n), u(n), v(n), acc(n);
    system.residual(t, zero, zero, zero, f);
    std::uniform_real_distribution<double> small(-1e-3, 1e-3);
    for (Index i = 0; i < n; ++i) u[i] = small(rng), v[i] = small(rng), acc[i] = small(rng);
    system.residual(t, u, v, acc, r);
    const Vector expected = f - (system.assemble_effective_matrix({1, 0, 0}, t) * acc +
                                 system.assemble_effective_matrix({0, 1, 0}, t) * v +
                                 system.assemble_effective_matrix({0, 0, 1}, t) * u);
    CHECK((r - expected).norm() <= 1e-10 * expected.norm());
  }
}

TEST_CASE("vehicles alone on the road: two at once equal each alone", "[traffic]") {
  // VehicleOnRoadSystem of two vehicles is block-diagonal: its residual is each vehicle's.
  Iso8608Spec iso;
  iso.x_begin = -50.0;
  iso.x_end = 60.0;
  const SampledProfile road = Iso8608Generator(iso).generate(3);
  const Vehicle truck(three_axle_truck(2e3));
  const Vehicle car(find_vehicle_preset("half_car")->spec);
  VehicleMotion back{25.0, 40.0};
  back.direction = Direction::backward;
  VehicleOnRoadSystem both(Traffic({{&truck, VehicleMotion{20.0, -30.0}}, {&car, back}}), road);
  VehicleOnRoadSystem first(truck, road, VehicleMotion{20.0, -30.0});
  VehicleOnRoadSystem second(Traffic(car, back), road);
  const Index n1 = truck.n_dofs(), n2 = car.n_dofs();
  Vector u = Vector::LinSpaced(n1 + n2, -1e-3, 2e-3), v = u.reverse(), a = 3.0 * u;
  Vector r(n1 + n2), r1(n1), r2(n2);
  both.residual(0.4, u, v, a, r);
  first.residual(0.4, u.head(n1), v.head(n1), a.head(n1), r1);
  second.residual(0.4, u.tail(n2), v.tail(n2), a.tail(n2), r2);
  CHECK(r.head(n1) == r1);
  CHECK(r.tail(n2) == r2);
}

TEST_CASE("moving forces: several at once, the exit of the last", "[traffic]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  MovingForce a{1e5, 20.0, -2.0};
  MovingForce b{6e4, 25.0, 17.0};
  b.direction = Direction::backward;
  const MovingForceSystem system(bridge, {a, b});
  CHECK(system.exit_time() == Approx(std::max(17.0 / 20.0, 17.0 / 25.0)));
}
