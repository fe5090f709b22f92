#pragma once
// The operators the modal analysis's Lanczos iterations apply (src/structure/modal_analysis.cpp,
// its only user): shift-invert solves through CHOLMOD's Cholesky factor, through the R of a QR of
// the stiffness root (SuiteSparseQR's, or Givens rotations into a band), band products and band
// Cholesky factors, and the standard form Uₘ (K − σM)⁻¹ Uₘᵀ of the band path. Each has the
// rows()/cols()/perform_op(x, y) interface Spectra's operators have (and set_shift where Spectra
// asks for it). docs/theory.md §2.2.1.

#include <SuiteSparseQR.hpp>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "../linalg/cholmod_view.hpp"
#include "vbi/core/error.hpp"
#include "vbi/linalg/band.hpp"
#include "vbi/linalg/cholmod_factor.hpp"

namespace vbi::modal_operators {

/// Spectra's shift-invert operator y = (K − σM)⁻¹ x through CHOLMOD's Cholesky factor. σ = 0
/// unless the spectrum is clustered (see lanczos_modes); K is positive definite for any
/// supported structure (pinned, clamped or on springs), and σ is kept below ω₁², so one
/// factorisation serves the whole iteration. Throws NumericalError if K − σM is not positive
/// definite (σ above ω₁²).
class CholeskyInverse {
 public:
  using Scalar = double;
  CholeskyInverse(const SparseMatrix& stiffness, const SparseMatrix& mass, double sigma)
      : n_(stiffness.rows()) {
    SparseMatrix shifted = stiffness - sigma * mass;
    shifted.makeCompressed();
    factor_.analyze(shifted);
    factor_.factorize(shifted);
  }
  Index rows() const { return n_; }
  Index cols() const { return n_; }
  void set_shift(const Scalar&) {}  // the shift is built into the factor
  void perform_op(const Scalar* x_in, Scalar* y_out) const { factor_.solve(x_in, y_out, 1); }

 private:
  Index n_;
  mutable CholmodFactor factor_;  // solve() reuses CHOLMOD workspace; Spectra calls it as const
};

/// y = K⁻¹ x for K = Gᵀ G through the sparse QR G E = Q R (Q discarded, E a column permutation):
/// Eᵀ K E = Rᵀ R, so K⁻¹ = E R⁻¹ R⁻ᵀ Eᵀ — two triangular solves on R, whose condition number is
/// cond(G) = √cond(K).
class QrInverse {
 public:
  using Scalar = double;
  explicit QrInverse(const SparseMatrix& root) : n_(root.cols()), work_(root.cols()) {
    cholmod_l_start(&common_);
    // A throw below skips the destructor: free what SuiteSparseQR allocated first.
    try {
      factorize(root);
    } catch (...) {
      release();
      throw;
    }
  }
  ~QrInverse() { release(); }
  QrInverse(const QrInverse&) = delete;
  QrInverse& operator=(const QrInverse&) = delete;

  Index rows() const { return n_; }
  Index cols() const { return n_; }
  void set_shift(const Scalar& sigma) { assert(sigma == 0.0), (void)sigma; }

 private:
  void factorize(const SparseMatrix& root) {
    // SuiteSparseQR takes 64-bit indices: a one-off copy of G, freed before the iteration.
    {
      Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long> g = root;
      g.makeCompressed();
      cholmod_sparse view = cholmod_view(g, 0);
      // No rank detection (SPQR_NO_TOL): a stable structure has full column rank, and a
      // dropped column would silently change the problem.
      const SuiteSparse_long rank = SuiteSparseQR<double>(SPQR_ORDERING_DEFAULT, SPQR_NO_TOL,
                                                          static_cast<SuiteSparse_long>(n_), &view,
                                                          &r_, &permutation_, &common_);
      if (r_ == nullptr || common_.status != CHOLMOD_OK)
        throw NumericalError("sparse QR of the stiffness root failed (CHOLMOD status " +
                             std::to_string(common_.status) + ")");
      if (rank < static_cast<SuiteSparse_long>(n_))
        throw NumericalError("the stiffness matrix is singular (rank " + std::to_string(rank) +
                             " of " + std::to_string(n_) +
                             "): the structure is not supported against rigid-body motion");
    }
    outer_ = static_cast<const SuiteSparse_long*>(r_->p);
    inner_ = static_cast<const SuiteSparse_long*>(r_->i);
    values_ = static_cast<const double*>(r_->x);
    // The diagonal of R is the last entry of each column (R is upper triangular, sorted).
    for (Index j = 0; j < n_; ++j) {
      const SuiteSparse_long last = outer_[j + 1] - 1;
      if (last < outer_[j] || inner_[last] != j || !(values_[last] != 0.0))
        throw NumericalError("the stiffness matrix is singular: R(" + std::to_string(j) + "," +
                             std::to_string(j) + ") = 0");
    }
  }
  void release() {
    cholmod_l_free_sparse(&r_, &common_);
    if (permutation_ != nullptr)
      cholmod_l_free(static_cast<size_t>(n_), sizeof(SuiteSparse_long), permutation_, &common_);
    permutation_ = nullptr;
    cholmod_l_finish(&common_);
  }

 public:
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    double* t = work_.data();
    for (Index k = 0; k < n_; ++k) t[k] = x_in[column(k)];
    // Rᵀ s = t (forward; column j of R is row j of Rᵀ), in place.
    for (Index j = 0; j < n_; ++j) {
      double sum = t[j];
      const SuiteSparse_long last = outer_[j + 1] - 1;
      for (SuiteSparse_long p = outer_[j]; p < last; ++p) sum -= values_[p] * t[inner_[p]];
      t[j] = sum / values_[last];
    }
    // R z = s (backward, column-oriented), in place.
    for (Index j = n_ - 1; j >= 0; --j) {
      const SuiteSparse_long last = outer_[j + 1] - 1;
      const double z = t[j] / values_[last];
      t[j] = z;
      for (SuiteSparse_long p = outer_[j]; p < last; ++p) t[inner_[p]] -= values_[p] * z;
    }
    for (Index k = 0; k < n_; ++k) y_out[column(k)] = t[k];
  }

 private:
  Index column(Index k) const { return permutation_ ? static_cast<Index>(permutation_[k]) : k; }

  Index n_;
  mutable cholmod_common common_{};
  cholmod_sparse* r_ = nullptr;
  SuiteSparse_long* permutation_ = nullptr;
  const SuiteSparse_long* outer_ = nullptr;
  const SuiteSparse_long* inner_ = nullptr;
  const double* values_ = nullptr;
  mutable Vector work_;  // perform_op is const for Spectra; the scratch vector is not shared
};

/// y = A x for a symmetric band A (Spectra's B operator: the mass matrix).
class BandProduct {
 public:
  using Scalar = double;
  explicit BandProduct(const BandDiagonals& band) : band_(band) {}
  Index rows() const { return band_.n(); }
  Index cols() const { return band_.n(); }
  void perform_op(const double* x, double* y) const { band_product(band_, x, y); }
  Vector operator*(const Vector& x) const {
    Vector y(x.size());
    perform_op(x.data(), y.data());
    return y;
  }

 private:
  const BandDiagonals& band_;
};

/// The band path's standard form. With M = Uₘᵀ Uₘ (band Cholesky; M is well conditioned),
/// K φ = λ M φ is Â y = λ y for Â = Uₘ⁻ᵀ K Uₘ⁻¹, y = Uₘ φ, and (Â − σ)⁻¹ = Uₘ (K − σM)⁻¹ Uₘᵀ.
/// Lanczos on it needs Euclidean inner products only: Spectra's M-inner-product Lanczos spent
/// five to seven M products a step on them. `Factor` applies (K − σM)⁻¹.
template <class Factor>
class StandardInverse {
 public:
  using Scalar = double;
  StandardInverse(const Band& mass_factor, std::unique_ptr<Factor> factor)
      : mass_factor_(mass_factor), factor_(std::move(factor)) {}
  Index rows() const { return mass_factor_.n(); }
  Index cols() const { return mass_factor_.n(); }
  void set_shift(const Scalar&) {}  // the shift is built into the factor
  /// x_in and y_out must not overlap. Uᵀ x goes straight into y_out and the solve and the product
  /// with U run in place there: no work vectors (16 B a DOF beside the Lanczos basis).
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    band_triangular_product(mass_factor_, true, x_in, y_out);
    factor_->perform_op(y_out, y_out);
    band_triangular_product(mass_factor_, false, y_out, y_out);
  }

 private:
  const Band& mass_factor_;
  std::unique_ptr<Factor> factor_;
};

/// The identity: the standard form's inner product (the estimate's "M" products), and the type
/// that sends the standard form to the thick-restart Lanczos (shift_invert_lanczos below).
struct IdentityProduct {
  using Scalar = double;
  Index n;
  Index rows() const { return n; }
  Index cols() const { return n; }
  const Vector& operator*(const Vector& x) const { return x; }
};

/// The band Cholesky factor U (A = Uᵀ U) of K − σM. Throws NumericalError at a pivot ≤ 0
/// (K − σM not positive definite: σ above λ₁).
class BandCholeskyInverse {
 public:
  using Scalar = double;
  BandCholeskyInverse(const BandDiagonals& stiffness, const BandDiagonals& mass, double sigma)
      : u_(band_cholesky(stiffness, &mass, sigma)), inverse_diagonal_(inverse_diagonal(u_)) {}
  Index rows() const { return u_.n(); }
  Index cols() const { return u_.n(); }
  void set_shift(const Scalar&) {}  // the shift is built into the factor
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    band_factor_solve(u_, inverse_diagonal_, x_in, y_out);
  }

 private:
  Band u_;
  std::vector<double> inverse_diagonal_;
};

/// y = K⁻¹ x for K = Gᵀ G through the R of a QR of G in the natural column order, by Givens
/// rotations row by row into an upper band R (Eᵀ K E = Rᵀ R with E = I): for a band K, R is an
/// upper band of K's half-bandwidth (R's pattern is that of K's Cholesky factor). The rows are
/// taken in the order of their first column, so a row meets only the last few rows of R; the
/// whole QR is O(n b²) — SuiteSparseQR's general multifrontal QR took ~0.9 s at 10⁶ DOFs.
/// cond(R) = cond(G) = √cond(K), as for the sparse QR.
class BandQrInverse {
 public:
  using Scalar = double;
  /// Nothing (`ok()` false) if a row of G spans more than b + 1 columns.
  BandQrInverse(const SparseMatrix& root, Index b) : u_(root.cols(), b) {
    const Index n = root.cols();
    const Eigen::SparseMatrix<double, Eigen::RowMajor, Index> rows = root;
    // The rows by their first column (a counting sort; empty rows are skipped).
    std::vector<Index> first(static_cast<std::size_t>(rows.rows()), -1), start(n + 1, 0);
    for (Index r = 0; r < rows.rows(); ++r) {
      const Index begin = rows.outerIndexPtr()[r], end = rows.outerIndexPtr()[r + 1];
      if (begin == end) continue;
      const Index c = rows.innerIndexPtr()[begin];
      if (rows.innerIndexPtr()[end - 1] - c > b) return;  // wider than the band: not ok
      first[static_cast<std::size_t>(r)] = c;
      ++start[c + 1];
    }
    for (Index c = 0; c < n; ++c) start[c + 1] += start[c];
    std::vector<Index> order(static_cast<std::size_t>(start[n]));
    {
      std::vector<Index> next(start.begin(), start.end() - 1);
      for (Index r = 0; r < rows.rows(); ++r)
        if (first[static_cast<std::size_t>(r)] >= 0)
          order[static_cast<std::size_t>(next[first[static_cast<std::size_t>(r)]]++)] = r;
    }
    // w: the row being rotated in, over columns k .. k + b for the current pivot k.
    std::vector<double> w(static_cast<std::size_t>(b + 1));
    for (const Index r : order) {
      std::fill(w.begin(), w.end(), 0.0);
      const Index k0 = first[static_cast<std::size_t>(r)];
      for (Index p = rows.outerIndexPtr()[r]; p < rows.outerIndexPtr()[r + 1]; ++p)
        w[static_cast<std::size_t>(rows.innerIndexPtr()[p] - k0)] = rows.valuePtr()[p];
      for (Index k = k0; k < n; ++k) {
        const Index width = std::min(b, n - 1 - k);  // row k of R: columns k .. k + width
        if (w[0] != 0.0) {
          const double rkk = u_.at(0, k);
          if (rkk == 0.0) {  // swap: w becomes row k of R, the old row goes on
            for (Index d = 0; d <= width; ++d)
              std::swap(u_.at(d, k + d), w[static_cast<std::size_t>(d)]);
          } else {
            const double rho = std::hypot(rkk, w[0]), c = rkk / rho, s = w[0] / rho;
            for (Index d = 0; d <= width; ++d) {
              double& rkj = u_.at(d, k + d);
              const double x = w[static_cast<std::size_t>(d)];
              const double rotated = c * rkj + s * x;
              w[static_cast<std::size_t>(d)] = c * x - s * rkj;
              rkj = rotated;
            }
            w[0] = 0.0;
          }
        }
        // Move the window on by one column; stop when nothing is left to rotate in.
        bool any = false;
        for (Index d = 0; d < b; ++d) {
          w[static_cast<std::size_t>(d)] = w[static_cast<std::size_t>(d + 1)];
          any = any || w[static_cast<std::size_t>(d)] != 0.0;
        }
        w[static_cast<std::size_t>(b)] = 0.0;
        if (!any) break;
      }
    }
    for (Index j = 0; j < n; ++j)
      if (!(u_.at(0, j) != 0.0))
        throw NumericalError("the stiffness matrix is singular: R(" + std::to_string(j) + "," +
                             std::to_string(j) +
                             ") = 0: the structure is not supported against rigid-body motion");
    inverse_diagonal_ = inverse_diagonal(u_);
    ok_ = true;
  }
  bool ok() const { return ok_; }
  Index rows() const { return u_.n(); }
  Index cols() const { return u_.n(); }
  void set_shift(const Scalar& sigma) { assert(sigma == 0.0), (void)sigma; }
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    band_factor_solve(u_, inverse_diagonal_, x_in, y_out);
  }

 private:
  Band u_;
  std::vector<double> inverse_diagonal_;
  bool ok_ = false;
};

}  // namespace vbi::modal_operators
