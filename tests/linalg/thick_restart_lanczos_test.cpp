// Thick-restart Lanczos (linalg/thick_restart_lanczos.hpp) against Eigen's dense symmetric
// eigensolver on the same matrices, and on spectra known exactly.
#include "vbi/linalg/thick_restart_lanczos.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <stdexcept>

using namespace vbi;

namespace {

Matrix random_symmetric(Index n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Matrix a(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i <= j; ++i) a(i, j) = a(j, i) = normal(rng);
  return a;
}

SymmetricOperator dense_operator(const Matrix& a) {
  return [&a](const double* x, double* y) {
    Eigen::Map<Vector>(y, a.rows()).noalias() = a * Eigen::Map<const Vector>(x, a.cols());
  };
}

/// max over the pairs of ‖A y − θ y‖ / |θ|, and of |YᵀY − I|.
void check_pairs(const Matrix& a, const LanczosEigenpairs& pairs, double residual_tolerance) {
  for (Index i = 0; i < pairs.values.size(); ++i) {
    const Vector y = pairs.vectors.col(i);
    CHECK((a * y - pairs.values[i] * y).norm() <= residual_tolerance * std::abs(pairs.values[i]));
  }
  const Matrix gram = pairs.vectors.transpose() * pairs.vectors;
  CHECK((gram - Matrix::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff() < 1e-12);
}

}  // namespace

TEST_CASE("Lanczos: largest-magnitude eigenvalues of a dense symmetric matrix, both signs",
          "[linalg]") {
  // A Wigner matrix: eigenvalues of both signs, the extreme ones not well separated.
  const Index n = 400;
  const Matrix a = random_symmetric(n, 5);
  const Vector exact =
      Eigen::SelfAdjointEigenSolver<Matrix>(a, Eigen::EigenvaluesOnly).eigenvalues();
  std::vector<double> by_magnitude(exact.data(), exact.data() + n);
  std::sort(by_magnitude.begin(), by_magnitude.end(),
            [](double p, double q) { return std::abs(p) > std::abs(q); });
  LanczosOptions options;
  options.count = 6;
  options.basis_size = 30;
  options.max_restarts = 2000;
  const LanczosEigenpairs pairs = largest_eigenpairs(n, dense_operator(a), options);
  REQUIRE(pairs.converged);
  REQUIRE(pairs.values.size() == 6);
  for (int i = 0; i < 6; ++i)
    CHECK(pairs.values[i] == Approx(by_magnitude[static_cast<std::size_t>(i)]).epsilon(1e-12));
  check_pairs(a, pairs, 1e-9);
  CHECK(pairs.n_restarts > 0);  // the restart path was taken
}

TEST_CASE("Lanczos: a shift-invert-like spectrum with a tight cluster", "[linalg]") {
  // ν = 1/(λ − σ) for λ_k = 1 + 10⁻³ k (k < 10, a cluster) and a tail far above: what many equal
  // spans give the modal analysis. Diagonal in a random orthonormal basis.
  const Index n = 600;
  Vector nu(n);
  for (Index k = 0; k < n; ++k) nu[k] = 1.0 / ((k < 10 ? 1.0 + 1e-3 * k : 2.0 + k) - 0.999);
  const Eigen::HouseholderQR<Matrix> qr(random_symmetric(n, 9));
  const Matrix q = qr.householderQ();
  const Matrix a = q * nu.asDiagonal() * q.transpose();
  LanczosOptions options;
  options.count = 10;
  options.basis_size = 21;
  const LanczosEigenpairs pairs = largest_eigenpairs(n, dense_operator(a), options);
  REQUIRE(pairs.converged);
  for (int i = 0; i < 10; ++i) CHECK(pairs.values[i] == Approx(nu[i]).epsilon(1e-12));
  check_pairs(a, pairs, 1e-9);
}

TEST_CASE("Lanczos: an invariant subspace smaller than the basis (three distinct eigenvalues)",
          "[linalg]") {
  // The Krylov space of any start vector has dimension 3: the run breaks down and must continue
  // in new directions to fill its basis, then report the repeated eigenvalue as often as asked.
  const Index n = 300;
  Vector d(n);
  for (Index k = 0; k < n; ++k) d[k] = k < 100 ? 5.0 : (k < 200 ? -2.0 : 0.5);
  const Matrix a = d.asDiagonal();
  LanczosOptions options;
  options.count = 4;
  options.basis_size = 12;
  const LanczosEigenpairs pairs = largest_eigenpairs(n, dense_operator(a), options);
  REQUIRE(pairs.converged);
  for (int i = 0; i < 4; ++i) CHECK(pairs.values[i] == Approx(5.0).epsilon(1e-12));
  check_pairs(a, pairs, 1e-9);
}

TEST_CASE("Lanczos: reproducible bits, non-convergence reported, bad options refused", "[linalg]") {
  const Index n = 200;
  const Matrix a = random_symmetric(n, 3);
  LanczosOptions options;
  options.count = 3;
  options.basis_size = 10;
  options.max_restarts = 1000;
  const LanczosEigenpairs first = largest_eigenpairs(n, dense_operator(a), options);
  const LanczosEigenpairs second = largest_eigenpairs(n, dense_operator(a), options);
  REQUIRE(first.converged);
  CHECK(first.values == second.values);
  CHECK(first.vectors == second.vectors);

  options.max_restarts = 0;  // a small basis on a Wigner spectrum cannot converge at once
  const LanczosEigenpairs stopped = largest_eigenpairs(n, dense_operator(a), options);
  CHECK_FALSE(stopped.converged);
  CHECK(stopped.values.size() == 0);

  options.count = 10;  // count must be below the basis size
  CHECK_THROWS_AS(largest_eigenpairs(n, dense_operator(a), options), std::invalid_argument);
  options.count = 3;
  options.basis_size = n + 1;
  CHECK_THROWS_AS(largest_eigenpairs(n, dense_operator(a), options), std::invalid_argument);
}
