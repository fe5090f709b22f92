// Growth detection: the coupled stability bound is an upper bound of the true highest frequency
// (and not absurdly above it), the displacement bounds are the documented scales, and a state past
// them stops the run naming the step, the time and the DOF.
#include "vbi/analysis/growth_guard.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

struct Counter final : Observer {
  int n = 0;
  void observe(const State&) override { ++n; }
};

/// The largest ω² of the assembled coupled (M, K(t)) with the wheels at `t` (dense, small).
double exact_highest_omega2(const VehicleBridgeSystem& system, double t) {
  const Matrix k = Matrix(system.assemble_effective_matrix({0, 0, 1}, t));
  const Matrix m = Matrix(system.assemble_effective_matrix({1, 0, 0}, t));
  const Matrix k_sym = 0.5 * (k + k.transpose());  // symmetric without tyre damping
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(k_sym, m, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff();
}

}  // namespace

TEST_CASE("growth bounds: the coupled frequency bound holds, stiff tyres included", "[analysis]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const SmoothRoad road;
  for (const double tyre_stiffness : {1.75e6, 3.5e12}) {
    VehicleSpec spec = find_vehicle_preset("half_car")->spec;
    for (Axle& a : spec.axles) a.tyre_stiffness = tyre_stiffness;
    const Vehicle vehicle(spec);
    const VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, 0.0});
    const double bound2 = std::pow(system.highest_circular_frequency(), 2);
    // Both axles on the deck (t = 0.5 s: front at 10 m, rear at 4.5 m) and one at a node.
    for (const double t : {0.5, 0.6375}) {
      const double exact2 = exact_highest_omega2(system, t);
      INFO("k_t " << tyre_stiffness << " t " << t << ": bound " << std::sqrt(bound2)
                  << " rad/s, exact " << std::sqrt(exact2));
      CHECK(bound2 >= exact2);
      CHECK(bound2 <= 3.0 * exact2);  // conservative, not useless
    }
  }
}

TEST_CASE("growth bounds: 1000 times the static deck deflection and axle compression",
          "[analysis]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const SmoothRoad road;
  const Vehicle vehicle(find_vehicle_preset("quarter_car")->spec);
  const VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, 0.0});
  const double weight = (16200.0 + 700.0) * 9.81;                             // [N]
  const double deck = weight * std::pow(15.0, 3) / (48.0 * 3.5e10 * 0.5273);  // W L³/(48 EJ) [m]
  const Vector& b = system.displacement_bounds();
  const BeamStructure& beam = bridge.beam();
  CHECK(b[beam.free_dof(10, 0)] == Approx(1000.0 * deck).epsilon(1e-12));
  CHECK(b[beam.free_dof(0, 1)] == Approx(1000.0 * 3.0 * deck / 15.0).epsilon(1e-12));
  const double compression = weight / 1.75e6 + weight / 4e5;  // tyre and suspension [m]
  CHECK(b[system.n_bridge_dofs() + 1] == Approx(1000.0 * compression).epsilon(1e-12));
  CHECK(system.describe_dof(system.n_bridge_dofs() + 1) == "axle 1");
  CHECK(system.describe_dof(beam.free_dof(10, 0)) ==
        "bridge DOF " + std::to_string(beam.free_dof(10, 0)) + " (deflection at x = 7.5 m)");
}

TEST_CASE("growth guard: passes physical states on, stops a grown one naming step, time, DOF",
          "[analysis]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const SmoothRoad road;
  const Vehicle vehicle(find_vehicle_preset("half_car")->spec);
  const VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, 0.0});
  Counter next;
  GrowthGuard guard(system, next);
  State s;
  s.u = 0.5 * system.displacement_bounds();
  s.v = Vector::Zero(system.n_dofs());
  s.a = Vector::Zero(system.n_dofs());
  s.step = 12;
  s.t = 0.012;
  guard.observe(s);
  CHECK(next.n == 1);
  const Index axle2 = system.n_bridge_dofs() + 3;
  s.u[axle2] = -2.0 * system.displacement_bounds()[axle2];
  try {
    guard.observe(s);
    FAIL("no exception");
  } catch (const NumericalError& e) {
    CHECK(e.step() == 12);
    CHECK(e.time() == 0.012);
    CHECK_THAT(e.what(), Catch::Contains("axle 2") && Catch::Contains("grew past"));
  }
  CHECK(next.n == 1);  // the grown state was not recorded

  // Any one DOF past its bound stops the run, one exactly at it does not, and a NaN elsewhere
  // (the finiteness check's to report) hides neither.
  const Vector& bounds = system.displacement_bounds();
  for (Index i = 0; i < system.n_dofs(); ++i) {
    INFO("DOF " << i);
    s.u = 0.5 * bounds;
    s.u[i] = bounds[i];
    CHECK_NOTHROW(guard.observe(s));
    s.u[i] = -std::nextafter(bounds[i], 2.0 * bounds[i]);
    s.u[(i + 1) % system.n_dofs()] = std::nan("");
    CHECK_THROWS_AS(guard.observe(s), NumericalError);
  }
}
