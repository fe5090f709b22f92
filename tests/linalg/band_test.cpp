// The band algebra of linalg/band.hpp against Eigen's dense LLT on the same matrices.
#include "vbi/linalg/band.hpp"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <random>

#include "vbi/core/error.hpp"

using namespace vbi;

namespace {

/// A random symmetric band matrix of half-bandwidth b, diagonally dominant by `margin` (SPD for
/// margin > 0), as a dense matrix.
Matrix random_band(Index n, Index b, double margin, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Matrix a = Matrix::Zero(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = std::max<Index>(0, j - b); i < j; ++i) a(i, j) = a(j, i) = uniform(rng);
  for (Index j = 0; j < n; ++j) a(j, j) = a.row(j).cwiseAbs().sum() + margin;
  return a;
}

Band band_of(const Matrix& a, Index b) { return to_band(SparseMatrix(a.sparseView()), b); }

}  // namespace

TEST_CASE("band LDLT solves equal a dense Cholesky solve, one to three columns, in place",
          "[linalg]") {
  const Index b = GENERATE(Index{1}, Index{3}, Index{5});
  const Index n = GENERATE(Index{1}, Index{4}, Index{40}, Index{301});
  const Matrix a = random_band(n, b, 0.5, 11);
  REQUIRE(half_bandwidth(SparseMatrix(a.sparseView())) == std::min(b, n - 1));
  Band factor = band_of(a, b);
  band_ldlt_in_place(factor);
  const Eigen::LLT<Matrix> reference(a);
  for (const int columns : {1, 2, 3}) {
    const Matrix x = Matrix::Random(n, columns);
    Matrix y(n, columns);
    band_ldlt_solve(factor, x.data(), y.data(), columns);
    const Matrix expected = reference.solve(x);
    INFO("n " << n << " b " << b << " columns " << columns);
    CHECK((y - expected).norm() <= 1e-13 * expected.norm());
    Matrix in_place = x;
    band_ldlt_solve(factor, in_place.data(), in_place.data(), columns);
    CHECK((in_place - y).norm() == 0.0);
  }
}

TEST_CASE("band LDLT refuses a matrix that is not positive definite, naming the column",
          "[linalg]") {
  Matrix a = random_band(30, 3, 0.5, 5);
  a(17, 17) = -1.0;  // the leading minor of order 18 is the first that is not positive
  Band factor = band_of(a, 3);
  CHECK_THROWS_WITH(band_ldlt_in_place(factor), Catch::Contains("column 17"));
  CHECK_THROWS_AS(band_ldlt_in_place(factor), NumericalError);
}

TEST_CASE("band Cholesky, its solve and product agree with the dense ones", "[linalg]") {
  const Matrix a = random_band(50, 3, 0.5, 3), m = random_band(50, 3, 1.0, 4);
  const BandDiagonals a_band(band_of(a, 3)), m_band(band_of(m, 3));
  const double sigma = 0.1;
  const Band u = band_cholesky(a_band, &m_band, sigma);
  const Eigen::LLT<Matrix> reference(a - sigma * m);
  const Matrix u_dense = reference.matrixU();
  for (Index j = 0; j < 50; ++j)
    for (Index d = 0; d <= std::min<Index>(3, j); ++d)
      CHECK(u.at(d, j) == Approx(u_dense(j - d, j)).epsilon(1e-12).margin(1e-14));
  const Vector x = Vector::Random(50);
  Vector y(50), product(50);
  band_factor_solve(u, inverse_diagonal(u), x.data(), y.data());
  CHECK((y - reference.solve(x)).norm() <= 1e-13 * y.norm());
  band_product(a_band, x.data(), product.data());
  CHECK((product - a * x).norm() <= 1e-14 * (a * x).norm());
  // U x in place (the modal operator's use) gives the same bits as into another vector.
  Vector ux(50), in_place = x;
  band_triangular_product(u, false, x.data(), ux.data());
  band_triangular_product(u, false, in_place.data(), in_place.data());
  CHECK(in_place == ux);
  CHECK((ux - u_dense * x).norm() <= 1e-14 * ux.norm());
}

TEST_CASE("band by diagonals: the entries of the band, zero padding on both ends", "[linalg]") {
  const Index b = GENERATE(Index{1}, Index{3}, Index{5});
  const Index n = GENERATE(Index{2}, Index{7}, Index{40});
  const Matrix a = random_band(n, b, 0.5, 29);
  const BandDiagonals diagonals(band_of(a, b));
  REQUIRE(diagonals.n() == n);
  REQUIRE(diagonals.b() == b);
  for (Index d = 0; d <= b; ++d) {
    for (Index i = -b; i < n + b; ++i) {
      const bool inside = i >= 0 && i + d < n;
      CHECK(diagonals.diagonal(d)[i] == (inside ? a(i, i + d) : 0.0));
    }
    for (Index j = d; j < n; ++j) CHECK(diagonals.at(d, j) == a(j - d, j));
  }
}
