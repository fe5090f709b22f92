#include "vbi/linalg/band.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

BandDiagonals::BandDiagonals(const Band& band)
    : n_(band.n()),
      b_(band.b()),
      stride_(band.n() + 2 * band.b()),
      a_(static_cast<std::size_t>((band.b() + 1) * (band.n() + 2 * band.b())), 0.0) {
  for (Index d = 0; d <= b_; ++d)
    for (Index i = 0; i + d < n_; ++i)
      a_[static_cast<std::size_t>(d * stride_ + b_ + i)] = band.at(d, i + d);
}

Index half_bandwidth(const SparseMatrix& matrix) {
  Index b = 0;
  for (Index j = 0; j < matrix.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(matrix, j); it; ++it)
      b = std::max<Index>(b, std::abs(it.row() - it.col()));
  return b;
}

Band to_band(const SparseMatrix& matrix, Index b) {
  Band band(matrix.rows(), b);
  for (Index j = 0; j < matrix.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(matrix, j); it; ++it)
      if (it.row() <= j) band.at(j - it.row(), j) = it.value();
  return band;
}

namespace {

// U is a band Cholesky factor, or the R of a QR of a stiffness root in the natural column order
// (the modal analysis); both are upper triangular with half-bandwidth b.
template <int B>
void band_factor_solve_impl(const Band& u, const double* r, const double* x, double* y) {
  const Index n = u.n(), b = B > 0 ? B : u.b();
  // Uᵀ z = x (forward: column j of U holds row j of Uᵀ). The recurrence runs through y[j − 1]:
  // that term comes last and the division is a product, to keep the dependency chain short.
  for (Index j = 0; j < n; ++j) {
    const double* a = u.column(j);
    double sum = x[j];
    if (j >= b) {
      for (Index d = b; d >= 1; --d) sum -= a[d] * y[j - d];
    } else {
      for (Index d = j; d >= 1; --d) sum -= a[d] * y[j - d];
    }
    y[j] = sum * r[j];
  }
  // U y = z (backward), row by row: y_j = (z_j − Σ_d U(j, j + d) y_(j + d)) / U(j, j).
  for (Index j = n - 1; j >= 0; --j) {
    double sum = y[j];
    if (j + b < n) {
      for (Index d = b; d >= 1; --d) sum -= u.at(d, j + d) * y[j + d];
    } else {
      for (Index d = n - 1 - j; d >= 1; --d) sum -= u.at(d, j + d) * y[j + d];
    }
    y[j] = sum * r[j];
  }
}

}  // namespace

void band_factor_solve(const Band& u, const std::vector<double>& inverse_diagonal, const double* x,
                       double* y) {
  if (u.b() == 3)
    band_factor_solve_impl<3>(u, inverse_diagonal.data(), x, y);
  else
    band_factor_solve_impl<0>(u, inverse_diagonal.data(), x, y);
}

std::vector<double> inverse_diagonal(const Band& u) {
  std::vector<double> r(static_cast<std::size_t>(u.n()));
  for (Index j = 0; j < u.n(); ++j) r[static_cast<std::size_t>(j)] = 1.0 / u.at(0, j);
  return r;
}

namespace {

/// Both factorisations' error for a pivot <= 0 at `column`.
[[noreturn]] void throw_not_positive_definite(Index column) {
  throw NumericalError("the matrix is not positive definite (column " + std::to_string(column) +
                       ")");
}

/// Overwrites the upper band of A with U (Uᵀ U = A).
void band_cholesky_in_place(Band& u) {
  const Index n = u.n(), b = u.b();
  for (Index j = 0; j < n; ++j) {
    const Index first = std::max<Index>(0, j - b);
    for (Index i = first; i <= j; ++i) {
      // A(i, j) − Σ_k U(k, i) U(k, j) over k in [max(first, i − b), i): the entries of U above
      // row i of column j and those of column i are final, A(i, j) is read before it is replaced.
      double s = u.at(j - i, j);
      for (Index k = std::max(first, i - b); k < i; ++k) s -= u.at(i - k, i) * u.at(j - k, j);
      if (i < j) {
        u.at(j - i, j) = s / u.at(0, i);
      } else {
        if (!(s > 0.0)) throw_not_positive_definite(j);
        u.at(0, j) = std::sqrt(s);
      }
    }
  }
}

}  // namespace

Band band_cholesky(const BandDiagonals& a, const BandDiagonals* b_matrix, double sigma) {
  assert(b_matrix == nullptr || b_matrix->b() == a.b());
  Band u(a.n(), a.b());
  for (Index j = 0; j < a.n(); ++j)
    for (Index d = 0; d <= std::min(a.b(), j); ++d)
      u.at(d, j) = b_matrix != nullptr ? a.at(d, j) - sigma * b_matrix->at(d, j) : a.at(d, j);
  band_cholesky_in_place(u);
  return u;
}

namespace {

template <int B>
void band_triangular_product_impl(const Band& u, bool transposed, const double* x, double* y) {
  const Index n = u.n(), b = B > 0 ? B : u.b();
  if (transposed) {
    for (Index j = 0; j < n; ++j) {
      const double* a = u.column(j);
      double sum = a[0] * x[j];
      if (j >= b) {
        for (Index d = 1; d <= b; ++d) sum += a[d] * x[j - d];
      } else {
        for (Index d = 1; d <= j; ++d) sum += a[d] * x[j - d];
      }
      y[j] = sum;
    }
  } else {
    for (Index i = 0; i < n; ++i) {
      double sum = u.at(0, i) * x[i];
      if (i + b < n) {
        for (Index d = 1; d <= b; ++d) sum += u.at(d, i + d) * x[i + d];
      } else {
        for (Index d = 1; d < n - i; ++d) sum += u.at(d, i + d) * x[i + d];
      }
      y[i] = sum;
    }
  }
}

}  // namespace

void band_triangular_product(const Band& u, bool transposed, const double* x, double* y) {
  if (u.b() == 3)
    band_triangular_product_impl<3>(u, transposed, x, y);
  else
    band_triangular_product_impl<0>(u, transposed, x, y);
}

void band_product(const BandDiagonals& a, const double* x, double* y) {
  // Row by row, y_i = Σ_d A(i, i ± d) x_(i ± d): no store feeds a later load.
  const Index n = a.n(), b = a.b();
  for (Index i = 0; i < n; ++i) {
    double sum = a.at(0, i) * x[i];
    const Index below = std::min(b, i), above = std::min(b, n - 1 - i);
    for (Index d = 1; d <= below; ++d) sum += a.at(d, i) * x[i - d];
    for (Index d = 1; d <= above; ++d) sum += a.at(d, i + d) * x[i + d];
    y[i] = sum;
  }
}

void band_ldlt_in_place(Band& a) {
  const Index n = a.n(), b = a.b();
  double scaled[max_band_bandwidth + 1];  // D(k) U(k, j) for the rows k above j in the band
  if (b > max_band_bandwidth)
    throw PreconditionError("band_ldlt_in_place", std::to_string(b),
                            "a half-bandwidth of at most " + std::to_string(max_band_bandwidth));
  for (Index j = 0; j < n; ++j) {
    const Index first = std::max<Index>(0, j - b);
    double diagonal = a.at(0, j);
    for (Index i = first; i < j; ++i) {
      // D(i) U(i, j) = A(i, j) − Σ_k U(k, i) D(k) U(k, j) over the rows k above i in both bands.
      double s = a.at(j - i, j);
      for (Index k = std::max(first, i - b); k < i; ++k) s -= a.at(i - k, i) * scaled[k - first];
      scaled[i - first] = s;
      const double u = s * a.at(0, i);  // at(0, i) holds 1 / D(i)
      a.at(j - i, j) = u;
      diagonal -= u * s;
    }
    if (!(diagonal > 0.0)) throw_not_positive_definite(j);
    a.at(0, j) = 1.0 / diagonal;
  }
}

namespace {

/// Solves one column (K = 1) or two side by side (K = 2) with half-bandwidth B (0: any). The
/// rows away from the ends take a loop of fixed length (unrolled for B > 0).
template <int K, int B>
void band_ldlt_solve_impl(const Band& f, const double* const* x, double* const* y) {
  const Index n = f.n(), b = B > 0 ? B : f.b();
  const double* data = f.data();
  const Index stride = b + 1;
  // Uᵀ w = x, forward: w_j = x_j − Σ_d U(j − d, j) w_(j − d), the w_(j − 1) term last.
  for (Index j = 0; j < n; ++j) {
    const double* column = data + j * stride;
    double sum[K];
    for (int c = 0; c < K; ++c) sum[c] = x[c][j];
    if (j >= b) {
      for (Index d = b; d >= 1; --d)
        for (int c = 0; c < K; ++c) sum[c] -= column[d] * y[c][j - d];
    } else {
      for (Index d = j; d >= 1; --d)
        for (int c = 0; c < K; ++c) sum[c] -= column[d] * y[c][j - d];
    }
    for (int c = 0; c < K; ++c) y[c][j] = sum[c];
  }
  // D z = w, then U y = z, backward: y_j = z_j − Σ_d U(j, j + d) y_(j + d), y_(j + 1) last.
  // U(j, j + d) is entry d of column j + d: d (b + 2) past column j's start.
  for (Index j = n - 1; j >= 0; --j) {
    const double* column = data + j * stride;
    double sum[K];
    for (int c = 0; c < K; ++c) sum[c] = y[c][j] * column[0];
    if (j + b < n) {
      for (Index d = b; d >= 1; --d)
        for (int c = 0; c < K; ++c) sum[c] -= column[d * (b + 2)] * y[c][j + d];
    } else {
      for (Index d = n - 1 - j; d >= 1; --d)
        for (int c = 0; c < K; ++c) sum[c] -= column[d * (b + 2)] * y[c][j + d];
    }
    for (int c = 0; c < K; ++c) y[c][j] = sum[c];
  }
}

/// The same solve for half-bandwidth 3 (every beam), the same operations in the same order (the
/// same bits), with the last three results of each sweep kept in registers. Each row's result
/// feeds the next row; read back from memory it would add a store-to-load forwarding delay to
/// that chain, which made the solve latency-bound at about twice this version's time a row
/// (docs/theory.md §4.7; benchmarks/README.md, "Seed crossings at 1 ms; the step at 10⁶ DOFs").
template <int K>
void band3_ldlt_solve(const Band& f, const double* const* x, double* const* y) {
  constexpr Index b = 3, stride = b + 1, right = b + 2;  // U(j, j + d) is d · right past column j
  const Index n = f.n();
  if (n <= 2 * b) {  // too short for the steady rows: the general loop
    band_ldlt_solve_impl<K, 3>(f, x, y);
    return;
  }
  const double* data = f.data();
  double previous1[K], previous2[K], previous3[K];  // the results one, two and three rows back
  // Forward, Uᵀ w = x: the first b rows have fewer terms; the w_(j − 1) term is subtracted last.
  for (Index j = 0; j < b; ++j) {
    const double* column = data + j * stride;
    for (int c = 0; c < K; ++c) {
      double sum = x[c][j];
      for (Index d = j; d >= 1; --d) sum -= column[d] * y[c][j - d];
      y[c][j] = sum;
    }
  }
  for (int c = 0; c < K; ++c) {
    previous1[c] = y[c][2];
    previous2[c] = y[c][1];
    previous3[c] = y[c][0];
  }
  for (Index j = b; j < n; ++j) {
    const double* column = data + j * stride;
    for (int c = 0; c < K; ++c) {
      double sum = x[c][j];
      sum -= column[3] * previous3[c];
      sum -= column[2] * previous2[c];
      sum -= column[1] * previous1[c];
      y[c][j] = sum;
      previous3[c] = previous2[c];
      previous2[c] = previous1[c];
      previous1[c] = sum;
    }
  }
  // Backward, D z = w and U y = z: the last b rows first, then the steady rows.
  for (Index j = n - 1; j >= n - b; --j) {
    const double* column = data + j * stride;
    for (int c = 0; c < K; ++c) {
      double sum = y[c][j] * column[0];
      for (Index d = n - 1 - j; d >= 1; --d) sum -= column[d * right] * y[c][j + d];
      y[c][j] = sum;
    }
  }
  for (int c = 0; c < K; ++c) {
    previous1[c] = y[c][n - 3];
    previous2[c] = y[c][n - 2];
    previous3[c] = y[c][n - 1];
  }
  for (Index j = n - 1 - b; j >= 0; --j) {
    const double* column = data + j * stride;
    for (int c = 0; c < K; ++c) {
      double sum = y[c][j] * column[0];
      sum -= column[3 * right] * previous3[c];
      sum -= column[2 * right] * previous2[c];
      sum -= column[1 * right] * previous1[c];
      y[c][j] = sum;
      previous3[c] = previous2[c];
      previous2[c] = previous1[c];
      previous1[c] = sum;
    }
  }
}

template <int K>
void band_ldlt_solve_columns(const Band& f, const double* const* x, double* const* y) {
  if (f.b() == 3)
    band3_ldlt_solve<K>(f, x, y);
  else
    band_ldlt_solve_impl<K, 0>(f, x, y);
}

}  // namespace

void band_ldlt_solve(const Band& ldlt, const double* const* x, double* const* y, int n_rhs) {
  int c = 0;
  for (; c + 1 < n_rhs; c += 2) band_ldlt_solve_columns<2>(ldlt, x + c, y + c);
  if (c < n_rhs) band_ldlt_solve_columns<1>(ldlt, x + c, y + c);
}

void band_ldlt_solve(const Band& ldlt, const double* x, double* y, int n_rhs) {
  const Index n = ldlt.n();
  int c = 0;
  for (; c + 1 < n_rhs; c += 2) {
    const double* xs[2] = {x + c * n, x + (c + 1) * n};
    double* ys[2] = {y + c * n, y + (c + 1) * n};
    band_ldlt_solve(ldlt, xs, ys, 2);
  }
  if (c < n_rhs) {
    const double* xs[1] = {x + c * n};
    double* ys[1] = {y + c * n};
    band_ldlt_solve(ldlt, xs, ys, 1);
  }
}

}  // namespace vbi
