#pragma once
/// \file
/// Symmetric band matrices and their band Cholesky and LDLᵀ factors. The beams number their DOFs
/// along the axis, so their mass and stiffness matrices have half-bandwidth b = 3 at any size; in
/// band form every product and triangular solve is one contiguous stream (no index arrays, no
/// scattered access), which is what the modal analysis of 10⁶-DOF bridges and each time step of a
/// small one are limited by. LAPACK's band routines (dpbtrf/dpbtrs) do the same in a
/// column-blocked layout whose calls cost more than a 40-DOF bridge's whole solve; these loops
/// are written for b ≤ 8.

#include <vector>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

/// A symmetric band matrix (or an upper-triangular band factor) of half-bandwidth b, stored by
/// column: at(d, j) = A(j − d, j) for d = 0..b (entries above the top row are zero).
class Band {
 public:
  Band() = default;
  Band(Index n, Index b) : n_(n), b_(b), a_(static_cast<std::size_t>((b + 1) * n), 0.0) {}
  Index n() const { return n_; }
  Index b() const { return b_; }
  double& at(Index d, Index j) { return a_[static_cast<std::size_t>(j * (b_ + 1) + d)]; }
  double at(Index d, Index j) const { return a_[static_cast<std::size_t>(j * (b_ + 1) + d)]; }
  const double* column(Index j) const { return a_.data() + j * (b_ + 1); }
  double* data() { return a_.data(); }
  const double* data() const { return a_.data(); }
  std::size_t size() const { return a_.size(); }

 private:
  Index n_ = 0, b_ = 0;
  std::vector<double> a_;
};

/// The widest band path the loops are meant for (every beam: 3).
constexpr Index max_band_bandwidth = 8;

/// The same symmetric band matrix held by diagonals: diagonal(d)[i] = A(i, i + d), d = 0..b,
/// each diagonal padded with b zeros before row 0 and after row n − 1 (readable, and zero
/// outside the matrix, for i in [−b, n + b)). A product row Σ_d A(i, i + d) x[i + d] +
/// A(i − d, i) x[i − d] then reads every array contiguously in i, so two rows can go side by
/// side in one vector register — the layout a vectorised product needs (Band's column layout is
/// the one a factorisation needs).
class BandDiagonals {
 public:
  BandDiagonals() = default;
  explicit BandDiagonals(const Band& band);
  Index n() const { return n_; }
  Index b() const { return b_; }
  /// Row i's entry A(i, i + d) at [i], for i in [−b, n + b).
  const double* diagonal(Index d) const { return a_.data() + d * stride_ + b_; }
  /// A(j − d, j) (Band::at's indexing), for 0 ≤ d ≤ min(b, j).
  double at(Index d, Index j) const { return diagonal(d)[j - d]; }

 private:
  Index n_ = 0, b_ = 0, stride_ = 0;
  std::vector<double> a_;
};

/// The largest |i − j| over the stored entries of `matrix`.
Index half_bandwidth(const SparseMatrix& matrix);

/// The upper triangle of a symmetric `matrix` in band form (half-bandwidth b ≥ its own).
Band to_band(const SparseMatrix& matrix, Index b);

/// y = A x for a symmetric band A held by diagonals (the beam's M and K).
void band_product(const BandDiagonals& a, const double* x, double* y);

/// The upper band U with Uᵀ U = A − σ B (B optional, of A's half-bandwidth), A and B held by
/// diagonals (the beam's K and M); U is a band by columns, the layout its solves need. Throws
/// NumericalError naming the column at a pivot ≤ 0 (not positive definite).
Band band_cholesky(const BandDiagonals& a, const BandDiagonals* b_matrix = nullptr,
                   double sigma = 0.0);

/// 1 / U(j, j) for each j: the solves multiply instead of dividing.
std::vector<double> inverse_diagonal(const Band& u);

/// y = A⁻¹ x for A = Uᵀ U (two streaming passes; y may be x).
void band_factor_solve(const Band& u, const std::vector<double>& inverse_diagonal, const double* x,
                       double* y);

/// Overwrites the upper band of A with its LDLᵀ factor, A = Uᵀ D U with U unit upper triangular:
/// at(d, j) = U(j − d, j) for d >= 1 and at(0, j) = 1 / D(j, j). Throws NumericalError naming the
/// column at a pivot D(j, j) <= 0 (not positive definite). Allocates nothing.
///
/// Why not Cholesky for the time loop: a band solve is a recurrence through the row before, so
/// its speed is that chain's latency. Cholesky's rows divide (or multiply by 1/U(j, j)) inside
/// the chain; with a unit diagonal the chain is one product and one difference, and the scaling
/// by 1/D is off it.
void band_ldlt_in_place(Band& a);

/// Y = A⁻¹ X for A in band_ldlt_in_place's form, n_rhs column-major columns of length n (Y may be
/// X). Two columns are solved side by side: their recurrences are independent, so each hides the
/// other's latency.
void band_ldlt_solve(const Band& ldlt, const double* x, double* y, int n_rhs);

/// The same for columns anywhere: y[c] = A⁻¹ x[c], c < n_rhs, each of length n (y[c] may be
/// x[c]; the columns must not overlap otherwise). The same operations as the contiguous form.
void band_ldlt_solve(const Band& ldlt, const double* const* x, double* const* y, int n_rhs);

/// y = Uᵀ x (`transposed`) or y = U x for an upper band U. y may be x for U x (rows in ascending
/// order, each reading only x at and after its own index), not for Uᵀ x.
void band_triangular_product(const Band& u, bool transposed, const double* x, double* y);

}  // namespace vbi
