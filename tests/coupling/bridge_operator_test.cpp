// BridgeOperator's band path against its general (CHOLMOD) path and the assembled matrices.
#include "vbi/coupling/bridge_operator.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <limits>

using namespace vbi;

TEST_CASE("bridge operator: band and general storage give the same products and solves",
          "[coupling]") {
  // 40 DOFs (the dense inverse is kept) and a two-span beam of 2 × 150 elements (599 DOFs).
  const bool large = GENERATE(false, true);
  BeamSpec spec;
  if (large) {
    spec.span_lengths = {15.0, 15.0};
    spec.elements_per_span = 150;
  }
  const Bridge bridge(spec, RayleighSpec{});
  BridgeOperator band(bridge), general(bridge, BridgeOperator::Storage::general);
  REQUIRE(band.banded());
  REQUIRE_FALSE(general.banded());
  const Index n = bridge.n_dofs();
  const SparseMatrix m = bridge.mass(), c = bridge.damping(), k = bridge.stiffness();
  const Vector u = Vector::Random(n) * 1e-3, v = Vector::Random(n) * 1e-2,
               a = Vector::Random(n) * 0.1;

  // r −= M a + C v + K u.
  Vector r_band = Vector::Random(n), r_general = r_band;
  const Vector expected = r_band - (m * a + c * v + k * u);
  band.subtract_forces(u, v, a, r_band);
  general.subtract_forces(u, v, a, r_general);
  const double scale = (m * a + c * v + k * u).norm();
  CHECK((r_band - expected).norm() <= 1e-12 * scale);
  CHECK((r_general - expected).norm() <= 1e-12 * scale);

  for (const EffectiveCoefficients coefficients :
       {EffectiveCoefficients{1.0, 7.1e-4, 3.4e-7}, EffectiveCoefficients{1e6, 1e3, 1.0}}) {
    const SparseMatrix effective =
        coefficients.mass * m + coefficients.damping * c + coefficients.stiffness * k;
    Vector y_band(n), y_general(n);
    band.apply(coefficients, u, y_band);
    general.apply(coefficients, u, y_general);
    const Vector y = effective * u;
    CHECK((y_band - y).norm() <= 1e-13 * y.norm());
    CHECK((y_general - y).norm() <= 1e-13 * y.norm());

    band.factorize(coefficients);
    general.factorize(coefficients);
    Matrix rhs = Matrix::Random(n, 3), x_band(n, 3), x_general(n, 3);
    band.solve(rhs.data(), x_band.data(), 3);
    general.solve(rhs.data(), x_general.data(), 3);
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
    CHECK((band.dense_inverse() != nullptr) == !large);
    if (!large) {
      CHECK((*band.dense_inverse() - *general.dense_inverse()).norm() <=
            1e-11 * general.dense_inverse()->norm());
    }
  }
  // Refactorised once per coefficient set, not per call.
  band.factorize({1e6, 1e3, 1.0});
  CHECK(band.n_factorizations() == 2);
  CHECK(general.n_factorizations() == 2);
}
