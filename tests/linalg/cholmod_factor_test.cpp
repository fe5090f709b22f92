#include "vbi/linalg/cholmod_factor.hpp"

#include <catch2/catch.hpp>

#include "vbi/core/error.hpp"

using namespace vbi;

namespace {
SparseMatrix laplacian(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + shift);
    if (i > 0) t.emplace_back(i, i - 1, -1.0);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}
}  // namespace

TEST_CASE("CHOLMOD factor solves SPD systems, several right-hand sides, refactorises", "[linalg]") {
  const SparseMatrix a = laplacian(50, 0.1);
  CholmodFactor factor;
  factor.analyze(a);
  factor.factorize(a);
  Matrix b = Matrix::Random(50, 3), x(50, 3);
  factor.solve(b.data(), x.data(), 3);
  CHECK((Matrix(a) * x - b).norm() < 1e-12 * b.norm());
  // Same pattern, new values: numeric refactorisation only.
  const SparseMatrix a2 = laplacian(50, 5.0);
  factor.factorize(a2);
  Vector y;
  factor.solve(Vector(b.col(0)), y);
  CHECK((a2 * y - b.col(0)).norm() < 1e-12 * b.norm());
  CHECK(factor.n_symbolic_analyses() == 1);
  CHECK(factor.n_numeric_factorizations() == 2);
}

TEST_CASE("CHOLMOD reports an indefinite matrix as a numerical error", "[linalg]") {
  CholmodFactor factor;
  CHECK_THROWS_AS(factor.factorize(laplacian(10, -3.0)), NumericalError);
}
