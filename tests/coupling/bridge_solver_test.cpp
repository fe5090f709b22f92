// The BridgeSolver implementations (make_bridge_solver): the band path against CHOLMOD's and the
// assembled matrices, the dense inverse beside either, and what the factory picks.
#include "vbi/coupling/bridge_solver.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "vbi/core/error.hpp"
#include "vbi/coupling/band_bridge_solver.hpp"

using namespace vbi;

TEST_CASE("bridge solver: band and CHOLMOD give the same products and solves", "[coupling]") {
  // 40 DOFs (the dense inverse is kept) and a two-span beam of 2 × 150 elements (599 DOFs).
  const bool large = GENERATE(false, true);
  BeamSpec spec;
  if (large) {
    spec.span_lengths = {15.0, 15.0};
    spec.elements_per_span = 150;
  }
  const Bridge bridge(spec, RayleighSpec{});
  BridgeSolverOptions cholmod;
  cholmod.factor = BridgeSolverOptions::Factor::cholmod;
  const auto band = make_bridge_solver(bridge), general = make_bridge_solver(bridge, cholmod);
  REQUIRE(band->solves_in_place());
  REQUIRE_FALSE(general->solves_in_place());
  // The band implementation, also behind a dense inverse (its products and solves).
  CHECK(band->band() != nullptr);
  CHECK(band->keeps_dense_inverse() == !large);
  CHECK(general->band() == nullptr);
  CHECK(general->keeps_dense_inverse() == !large);
  const Index n = bridge.n_dofs();
  const SparseMatrix m = bridge.mass(), c = bridge.damping(), k = bridge.stiffness();
  const Vector u = Vector::Random(n) * 1e-3, v = Vector::Random(n) * 1e-2,
               a = Vector::Random(n) * 0.1;

  // r −= M a + C v + K u.
  Vector r_band = Vector::Random(n), r_general = r_band;
  const Vector expected = r_band - (m * a + c * v + k * u);
  band->subtract_forces(u, v, a, r_band);
  general->subtract_forces(u, v, a, r_general);
  const double scale = (m * a + c * v + k * u).norm();
  CHECK((r_band - expected).norm() <= 1e-12 * scale);
  CHECK((r_general - expected).norm() <= 1e-12 * scale);
  // r = 0 − (M a + C v + K u): the same bits as subtract_forces on a zeroed r.
  for (BridgeSolver* solver : {band.get(), general.get()}) {
    Vector zeroed = Vector::Zero(n), negated = Vector::Random(n);
    solver->subtract_forces(u, v, a, zeroed);
    solver->negated_forces(u, v, a, negated);
    CHECK(negated == zeroed);
  }

  for (const EffectiveCoefficients coefficients :
       {EffectiveCoefficients{1.0, 7.1e-4, 3.4e-7}, EffectiveCoefficients{1e6, 1e3, 1.0}}) {
    const SparseMatrix effective =
        coefficients.mass * m + coefficients.damping * c + coefficients.stiffness * k;
    Vector y_band(n), y_general(n);
    band->apply(coefficients, u, y_band);
    general->apply(coefficients, u, y_general);
    const Vector y = effective * u;
    CHECK((y_band - y).norm() <= 1e-13 * y.norm());
    CHECK((y_general - y).norm() <= 1e-13 * y.norm());

    band->factorize(coefficients);
    general->factorize(coefficients);
    Matrix rhs = Matrix::Random(n, 3), x_band(n, 3), x_general(n, 3);
    band->solve(rhs.data(), x_band.data(), 3);
    general->solve(rhs.data(), x_general.data(), 3);
    // Backward error: the residual against ‖A‖ ‖x‖ (‖A‖ up to 1e10 here, ‖A⁻¹‖ small).
    const double residual_band = (Matrix(effective * x_band) - rhs).norm();
    const double residual_general = (Matrix(effective * x_general) - rhs).norm();
    CHECK(residual_band <= 1e-14 * effective.norm() * x_band.norm());
    CHECK(residual_general <= 1e-14 * effective.norm() * x_general.norm());
    // Two factorisations order their sums differently, so the solutions differ by what the
    // conditioning makes of each one's residual: x_band − x_general = A⁻¹ (r_band − r_general),
    // ‖·‖ ≤ ‖A⁻¹‖₂ (‖r_band‖ + ‖r_general‖), plus ε ‖A‖₂ ‖x‖ a solve for the rounding of the
    // residuals' own evaluation (A symmetric positive definite: ‖A⁻¹‖₂ = 1 / λ_min).
    const Eigen::VectorXd lambda =
        Eigen::SelfAdjointEigenSolver<Matrix>(Matrix(effective), Eigen::EigenvaluesOnly)
            .eigenvalues();
    const double eps = std::numeric_limits<double>::epsilon();
    CHECK((x_band - x_general).norm() <=
          (residual_band + residual_general + 2.0 * eps * lambda.maxCoeff() * x_general.norm()) /
              lambda.minCoeff());
    // Columns anywhere, in place where the solver allows it: the block solve's bits.
    Matrix in_place = rhs;
    const double* inputs[3] = {in_place.col(0).data(), in_place.col(1).data(),
                               in_place.col(2).data()};
    double* outputs[3] = {in_place.col(0).data(), in_place.col(1).data(), in_place.col(2).data()};
    band->solve(inputs, outputs, 3);
    CHECK(in_place == x_band);
    CHECK((band->dense_inverse() != nullptr) == !large);
    CHECK((general->dense_inverse() != nullptr) == !large);
    if (!large) {
      CHECK((*band->dense_inverse() - *general->dense_inverse()).norm() <=
            1e-11 * general->dense_inverse()->norm());
      const Matrix identity = effective * *band->dense_inverse();
      CHECK((identity - Matrix::Identity(n, n)).norm() <= 1e-10 * std::sqrt(double(n)));
    }
  }
  // Refactorised once per coefficient set, not per call.
  band->factorize({1e6, 1e3, 1.0});
  CHECK(band->n_factorizations() == 2);
  CHECK(general->n_factorizations() == 2);
}

TEST_CASE("bridge solver: the factory's choices and refusals", "[coupling]") {
  BeamSpec spec;
  spec.elements_per_span = 60;  // 120 DOFs: past the dense inverse
  const Bridge bridge(spec, RayleighSpec{});
  BridgeSolverOptions options;
  options.factor = BridgeSolverOptions::Factor::band;
  const auto band = make_bridge_solver(bridge, options);
  REQUIRE(band->band() != nullptr);
  CHECK(band->band()->fused_sweeps());
  CHECK(band->band()->sweep_kernel() == widest_sweep_kernel());
  // A dense inverse on request above the default limit, and none below it when switched off.
  options.dense_inverse_limit = 200;
  const auto wrapped = make_bridge_solver(bridge, options);
  wrapped->factorize({1.0, 1e-3, 1e-6});
  CHECK(wrapped->dense_inverse() != nullptr);
  CHECK(wrapped->keeps_dense_inverse());
  REQUIRE(wrapped->band() != nullptr);  // the wrapped band solver's
  CHECK(wrapped->band()->n_dofs() == bridge.n_dofs());
  CHECK(wrapped->band() != band->band());
  spec.elements_per_span = 20;
  const Bridge seed(spec, RayleighSpec{});
  options.dense_inverse_limit = 0;
  const auto plain = make_bridge_solver(seed, options);
  plain->factorize({1.0, 1e-3, 1e-6});
  CHECK(plain->dense_inverse() == nullptr);
  // Each solver holds its own build of the sweep; one this processor does not run is refused.
  for (const SweepKernel kernel : {SweepKernel::sse2, SweepKernel::avx2, SweepKernel::avx512}) {
    options.sweep_kernel = kernel;
    if (runs_sweep_kernel(kernel))
      CHECK(make_bridge_solver(bridge, options)->band()->sweep_kernel() == kernel);
    else
      CHECK_THROWS_AS(make_bridge_solver(bridge, options), PreconditionError);
  }
}
