// The condensed (Schur-complement) solve and the matrix-free products of the coupled system
// against the monolithic coupled matrix, factorised by Eigen's SparseLU (it is unsymmetric with
// tyre damping); factorisations and allocations in the time loop.
#include "vbi/coupling/vehicle_bridge_system.hpp"

#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <random>

#include "../support/vehicles.hpp"
#include "vbi/core/error.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/time_loop.hpp"
#include "vbi/time/wilson_theta.hpp"

using namespace vbi;

namespace {

using vbi::test::rigid_train;
using vbi::test::three_axle_truck;

}  // namespace

TEST_CASE("condensed solve equals a monolithic SparseLU solve of the coupled matrix",
          "[coupling]") {
  // 20 elements: the bridge solve goes through the dense inverse (40 DOFs); 60 elements (120
  // DOFs): through the band LDLᵀ solves, or with the general storage CHOLMOD's.
  const int elements = GENERATE(20, 60);
  const auto factor =
      GENERATE(BridgeSolverOptions::Factor::automatic, BridgeSolverOptions::Factor::cholmod);
  BeamSpec spec;
  spec.elements_per_span = elements;
  const Bridge bridge(spec, RayleighSpec{});
  BridgeSolverOptions options;
  options.factor = factor;
  const auto bridge_solver = make_bridge_solver(bridge, options);
  REQUIRE(bridge_solver->solves_in_place() == (factor == BridgeSolverOptions::Factor::automatic));
  const SmoothRoad road;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  // The three-axle truck (fixed-capacity algebra) and a 32-axle rigid train (34 DOFs + 32
  // wheels: the heap algebra; up to 12 wheels on the 15 m deck at once).
  const int n_train_axles = GENERATE(0, 32);
  for (const double ct : {0.0, 5e3}) {
    const Vehicle vehicle(n_train_axles == 0 ? three_axle_truck(ct)
                                             : rigid_train(n_train_axles, ct));
    VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -6.0},
                               bridge_solver.get());
    const Index n = system.n_dofs();
    // Positions: all off, partly on, all on, partly off the bridge; arbitrary coefficients.
    for (const double t : {0.0, 0.35, 0.5, 0.8, 1.05, 1.6, 2.5}) {
      for (const EffectiveCoefficients c :
           {EffectiveCoefficients{1.0, 0.0005, 1.6e-7}, EffectiveCoefficients{1.0, 0.0, 0.0},
            EffectiveCoefficients{4e6, 2e3, 1.0}}) {
        Vector b(n);
        for (Index i = 0; i < n; ++i) b[i] = uniform(rng);
        Vector x(n);
        system.solve(c, t, b, x);
        const SparseMatrix a = system.assemble_effective_matrix(c, t);
        Eigen::SparseLU<SparseMatrix> lu(a);
        REQUIRE(lu.info() == Eigen::Success);
        const Vector x_lu = lu.solve(b);
        INFO("elements " << elements << " axles " << vehicle.n_axles() << " t " << t << " c_t "
                          << ct << " cm " << c.mass);
        CHECK((x - x_lu).norm() <= 1e-10 * x_lu.norm());
        // apply() is the same matrix.
        Vector y(n);
        system.apply(c, t, x, y);
        CHECK((y - a * x).norm() <= 1e-10 * (a * x).norm());
      }
    }
  }
}

TEST_CASE("residual is f - (M a + C v + K u) of the assembled matrices", "[coupling]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{});
  const SmoothRoad road;
  const int n_train_axles = GENERATE(0, 32);
  const Vehicle vehicle(n_train_axles == 0 ? three_axle_truck(3e3) : rigid_train(n_train_axles, 3e3));
  VehicleBridgeSystem system(bridge, vehicle, road, VehicleMotion{20.0, -6.0});
  const Index n = system.n_dofs();
  const double t = 0.6;
  const Vector zero = Vector::Zero(n);
  Vector f(n), r(n);
  system.residual(t, zero, zero, zero, f);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-1e-3, 1e-3);
  Vector u(n), v(n), a(n);
  for (Index i = 0; i < n; ++i) u[i] = uniform(rng), v[i] = uniform(rng), a[i] = uniform(rng);
  system.residual(t, u, v, a, r);
  const SparseMatrix m = system.assemble_effective_matrix({1, 0, 0}, t);
  const SparseMatrix c = system.assemble_effective_matrix({0, 1, 0}, t);
  const SparseMatrix k = system.assemble_effective_matrix({0, 0, 1}, t);
  const Vector expected = f - (m * a + c * v + k * u);
  CHECK((r - expected).norm() <= 1e-10 * expected.norm());
}
