#include "vbi/structure/modal_analysis.hpp"

#include <Spectra/MatOp/SparseCholesky.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <SuiteSparseQR.hpp>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "vbi/core/error.hpp"
#include "vbi/linalg/band.hpp"
#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/linalg/thick_restart_lanczos.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {
namespace {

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
      cholmod_sparse view{};
      view.nrow = static_cast<size_t>(g.rows());
      view.ncol = static_cast<size_t>(g.cols());
      view.nzmax = static_cast<size_t>(g.nonZeros());
      view.p = g.outerIndexPtr();
      view.i = g.innerIndexPtr();
      view.x = g.valuePtr();
      view.stype = 0;
      view.itype = CHOLMOD_LONG;
      view.xtype = CHOLMOD_REAL;
      view.dtype = CHOLMOD_DOUBLE;
      view.sorted = 1;
      view.packed = 1;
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
  explicit BandProduct(const Band& band) : band_(band) {}
  Index rows() const { return band_.n(); }
  Index cols() const { return band_.n(); }
  void perform_op(const double* x, double* y) const { band_product(band_, x, y); }
  Vector operator*(const Vector& x) const {
    Vector y(x.size());
    perform_op(x.data(), y.data());
    return y;
  }

 private:
  const Band& band_;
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
      : mass_factor_(mass_factor),
        factor_(std::move(factor)),
        t_(mass_factor.n()),
        s_(mass_factor.n()) {}
  Index rows() const { return mass_factor_.n(); }
  Index cols() const { return mass_factor_.n(); }
  void set_shift(const Scalar&) {}  // the shift is built into the factor
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    band_triangular_product(mass_factor_, true, x_in, t_.data());
    factor_->perform_op(t_.data(), s_.data());
    band_triangular_product(mass_factor_, false, s_.data(), y_out);
  }

 private:
  const Band& mass_factor_;
  std::unique_ptr<Factor> factor_;
  mutable Vector t_, s_;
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
  BandCholeskyInverse(const Band& stiffness, const Band& mass, double sigma)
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

/// Fixes each column's sign: its largest-magnitude entry positive (a reproducible choice).
void fix_signs(Matrix& shapes) {
  for (Index i = 0; i < shapes.cols(); ++i) {
    Index at = 0;
    shapes.col(i).cwiseAbs().maxCoeff(&at);
    if (shapes(at, i) < 0.0) shapes.col(i) *= -1.0;
  }
}

Modes dense_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count,
                  bool with_shapes) {
  const Matrix k = Matrix(stiffness), m = Matrix(mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(
      k, m, with_shapes ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) throw NumericalError("dense eigen-solver failed");
  Modes modes;
  modes.omega.resize(count);
  for (int i = 0; i < count; ++i) {
    if (!(solver.eigenvalues()[i] > 0.0))
      throw NumericalError("the stiffness matrix is singular or indefinite (eigenvalue " +
                           std::to_string(i + 1) + " is " + format_number(solver.eigenvalues()[i]) +
                           ")");
    modes.omega[i] = std::sqrt(solver.eigenvalues()[i]);
  }
  if (with_shapes) {
    // Eigen normalises the eigenvectors of the generalised problem to φᵀ M φ = 1.
    modes.shapes = solver.eigenvectors().leftCols(count);
    fix_signs(modes.shapes);
  }
  return modes;
}

/// The converged eigenpairs of Spectra's shift-invert Lanczos, or nothing.
struct LanczosResult {
  bool converged = false;
  Vector lambda;   ///< ascending λ = ω² [1/s²]
  Matrix vectors;  ///< M-orthonormal, in the order of lambda
};

/// Spectra's B operator for a sparse mass matrix.
inline Spectra::SparseSymMatProd<double> mass_operator(const SparseMatrix& mass) {
  return Spectra::SparseSymMatProd<double>(mass);
}
inline BandProduct mass_operator(const BandProduct& mass) { return mass; }

template <class Inverse, class Mass>
LanczosResult shift_invert_lanczos(Inverse& inverse, const Mass& mass, int count, Index ncv,
                                   double sigma, int max_restarts) {
  auto mass_op = mass_operator(mass);
  Spectra::SymGEigsShiftSolver<Inverse, decltype(mass_op), Spectra::GEigsMode::ShiftInvert> eigs(
      inverse, mass_op, count, ncv, sigma);
  eigs.init();
  // Relative tolerance on the Ritz residuals; the eigenvalues are accurate to about its square.
  eigs.compute(Spectra::SortRule::LargestMagn, max_restarts, 1e-10);
  LanczosResult result;
  if (eigs.info() != Spectra::CompInfo::Successful) return result;
  result.converged = true;
  // Spectra sorts the back-transformed λ = σ + 1/ν largest first: reverse to ascending.
  result.lambda = eigs.eigenvalues().reverse();
  result.vectors = eigs.eigenvectors();       // a copy of Spectra's Ritz vectors, moved in
  result.vectors.rowwise().reverseInPlace();  // no second copy at the modal phase's peak
  return result;
}

/// The standard form (the band path: Euclidean inner product) takes the thick-restart Lanczos
/// of linalg/thick_restart_lanczos.hpp, whose passes over the basis are what a 10⁶-DOF step
/// costs; the generalised form's M inner product stays with Spectra.
template <class Inverse>
LanczosResult shift_invert_lanczos(Inverse& inverse, const IdentityProduct& identity, int count,
                                   Index ncv, double sigma, int max_restarts) {
  LanczosOptions options;
  options.count = count;
  options.basis_size = ncv;
  options.max_restarts = max_restarts;
  options.tolerance = 1e-10;  // as for Spectra above
  LanczosEigenpairs pairs = largest_eigenpairs(
      identity.n, [&](const double* x, double* y) { inverse.perform_op(x, y); }, options);
  LanczosResult result;
  if (!pairs.converged) return result;
  // ν = 1/(λ − σ): λ = σ + 1/ν, ascending (the columns permuted in place, not copied).
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  const auto lambda_of = [&](int i) { return sigma + 1.0 / pairs.values[i]; };
  std::stable_sort(order.begin(), order.end(),
                   [&](int p, int q) { return lambda_of(p) < lambda_of(q); });
  result.lambda.resize(count);
  for (int i = 0; i < count; ++i) result.lambda[i] = lambda_of(order[static_cast<std::size_t>(i)]);
  result.vectors = std::move(pairs.vectors);
  std::vector<bool> placed(static_cast<std::size_t>(count), false);
  for (int start = 0; start < count; ++start) {  // follow each cycle of the permutation
    if (placed[static_cast<std::size_t>(start)]) continue;
    int i = start;
    while (true) {
      placed[static_cast<std::size_t>(i)] = true;
      const int from = order[static_cast<std::size_t>(i)];
      if (from == start) break;
      result.vectors.col(i).swap(result.vectors.col(from));
      i = from;
    }
  }
  result.converged = true;
  return result;
}

/// An upper bound of the lowest eigenvalue λ₁ = ω₁², close to it: the smallest Ritz value of
/// `steps` plain (three-term, unrestarted) Lanczos steps on K⁻¹M in the M inner product. The
/// extreme Ritz value converges fast in value even inside a cluster, where the vectors do not.
struct LowestEstimate {
  double lambda1;  ///< ≥ λ₁, close to it [1/s²]
  double ratio;    ///< λ̃₂/λ̃₁ (≥ 1): near 1 for a clustered spectrum
};

template <class Inverse, class Mass>
LowestEstimate lowest_eigenvalue_estimate(const Inverse& inverse, const Mass& mass, int steps) {
  const Index n = mass.rows();
  Vector q = Vector::Ones(n), q_previous = Vector::Zero(n), w(n), mq(n);
  // A smooth-free start: alternate signs over a deterministic pattern (no RNG needed).
  for (Index i = 0; i < n; ++i) q[i] = 1.0 + 0.5 * std::sin(0.7 * static_cast<double>(i));
  q /= std::sqrt(q.dot(mass * q));
  std::vector<double> alpha, beta;
  double beta_previous = 0.0;
  for (int j = 0; j < steps; ++j) {
    mq.noalias() = mass * q;
    inverse.perform_op(mq.data(), w.data());
    const double a = w.dot(mq);
    w -= a * q + beta_previous * q_previous;
    const double b = std::sqrt(std::max(0.0, w.dot(mass * w)));
    alpha.push_back(a);
    if (!(b > 1e-14 * std::abs(a))) break;  // invariant subspace found
    beta.push_back(b);
    q_previous.swap(q);
    q = w / b;
    beta_previous = b;
  }
  const Index m = static_cast<Index>(alpha.size());
  Matrix t = Matrix::Zero(m, m);
  for (Index i = 0; i < m; ++i) {
    t(i, i) = alpha[i];
    if (i + 1 < m) t(i, i + 1) = t(i + 1, i) = beta[i];
  }
  const Vector nu =
      Eigen::SelfAdjointEigenSolver<Matrix>(t, Eigen::EigenvaluesOnly).eigenvalues();  // ascending
  if (!(nu[m - 1] > 0.0)) throw NumericalError("the stiffness matrix is not positive definite");
  // Plain Lanczos may repeat a converged Ritz value ("ghosts"); the next distinct one counts.
  double second = m > 1 ? nu[m - 2] : 0.0;
  for (Index i = m - 2; i >= 0 && nu[m - 1] - nu[i] < 1e-6 * nu[m - 1]; --i)
    second = i ? nu[i - 1] : 0.0;
  return {1.0 / nu[m - 1], second > 0.0 ? nu[m - 1] / second : 1e300};
}

/// Lanczos on (K − σM)⁻¹ M in the M inner product. With a stiffness root G, each eigenvalue is
/// then taken as the Rayleigh quotient λ = |G φ|² / (φᵀ M φ) of its Lanczos vector: the Ritz
/// values inherit the O(ε cond(G)) error of the triangular solves (1e-5 on ω₁ at 5·10⁴ elements
/// per span), whereas the quotient is quadratic in the error of φ and G φ has no cancellation of
/// large terms, so it is accurate to ~1e-11 there (benchmarks/README.md, "Modal analysis").
///
/// σ = 0 first, with a basis of 2·count + 1 vectors (at least 20): that converges in a few
/// restarts when the wanted frequencies are well separated. Many equal spans cluster them (N
/// spans: N modes in one narrow band, the lowest ten within ~10⁻³ of each other for N = 1000),
/// and a restarted Lanczos at σ = 0 then crawls (its speed depends on the gaps relative to the
/// whole spectrum). If σ = 0 has not converged after a few restarts, the shift moves just below
/// ω₁²: σ = λ̃₁ (1 − δ) from a Lanczos estimate λ̃₁ ≥ λ₁, so that 1/(λ − σ) spreads the cluster
/// over a wide range. δ starts at 10⁻³ and grows ×4 while K − σM is not positive definite
/// (σ above λ₁), which CHOLMOD's Cholesky detects.
/// `recover` maps the Lanczos vectors (in place) to mode shapes, M-orthonormal; `true_mass`
/// is M (the Rayleigh quotients). The general path: `mass` is M and `recover` nothing.
template <class Inverse, class Mass, class MakeShifted, class Recover, class TrueMass>
Modes lanczos_modes(Inverse& inverse, const Mass& mass, const MakeShifted& make_shifted, int count,
                    bool with_shapes, const SparseMatrix* stiffness_root, const Recover& recover,
                    const TrueMass& true_mass) {
  const Index n = mass.rows();
  const Index ncv = std::min<Index>(n, std::max<Index>(2 * count + 1, 20));
  // 40 plain Lanczos steps tell a clustered spectrum (λ₂ < 1.5 λ₁: three or more nearly equal
  // spans) from a separated one before any restarted run is spent on it.
  const LowestEstimate estimate = lowest_eigenvalue_estimate(inverse, mass, 40);
  LanczosResult result;
  if (estimate.ratio > 1.5) {
    result = shift_invert_lanczos(inverse, mass, count, ncv, 0.0, 50);
  }
  if (!result.converged) {
    // σ just below λ₁: a positive definite K − σM (its Cholesky succeeds) bounds λ₁ from below,
    // an indefinite one (it fails) from above. From λ̃₁ (1 − 10⁻⁴) down in steps ×4 until one
    // succeeds, then halving [σ, upper] while it is wider than 4·10⁻⁵ λ̃₁ (a few
    // factorisations, cheap on the band path): once λ₁ − σ is below the cluster's width, the
    // wanted 1/(λ − σ) are spread over a range ~ their own and Lanczos converges in a couple of
    // restarts (28 operator applications for 1 000 spans, against 46 at δ = 10⁻³). The test is
    // blurred by the factorisation's round-off within ~ε cond(K) λ₁ of λ₁ (10⁻⁵ for 500
    // elements a span), below the 4·10⁻⁵ stop; a σ slightly above λ₁ would be harmless anyway
    // (shift-invert finds the eigenvalues nearest σ on both sides).
    double upper = estimate.lambda1, sigma = 0.0;
    decltype(make_shifted(sigma)) shifted;
    for (double delta = 1e-4; delta <= 0.5 && !shifted; delta *= 4.0) {
      try {
        shifted = make_shifted(estimate.lambda1 * (1.0 - delta));
        sigma = estimate.lambda1 * (1.0 - delta);
      } catch (const NumericalError&) {
        upper = estimate.lambda1 * (1.0 - delta);
      }
    }
    while (shifted && upper - sigma > 4e-5 * estimate.lambda1) {
      const double middle = 0.5 * (sigma + upper);
      try {
        shifted = make_shifted(middle);
        sigma = middle;
      } catch (const NumericalError&) {
        upper = middle;
      }
    }
    if (shifted) {
      result = shift_invert_lanczos(*shifted, mass, count, ncv, sigma, 300);
      if (result.converged && !(result.lambda[0] <= estimate.lambda1 * (1.0 + 1e-6)))
        result.converged = false;  // missed modes (see below): the ladder below decides
    }
    shifted.reset();
  }
  if (!result.converged) {
    for (double delta = 1e-3; !result.converged; delta *= 4.0) {
      if (delta > 0.5)
        throw NumericalError("Lanczos eigen-solver did not converge for " + std::to_string(count) +
                             " modes of " + std::to_string(n) + " DOFs");
      const double sigma = estimate.lambda1 * (1.0 - delta);
      decltype(make_shifted(sigma)) shifted;
      try {
        shifted = make_shifted(sigma);
      } catch (const NumericalError&) {
        continue;  // σ above λ₁: K − σM indefinite; move it down
      }
      result = shift_invert_lanczos(*shifted, mass, count, ncv, sigma, 300);
      // The shifted factor is only as accurate as K's Cholesky: on a mesh too fine for it the
      // run can converge to wrong pairs. The estimate bounds λ₁ from above; a lowest λ far
      // above it means the shifted run missed modes, and the unshifted run decides.
      if (result.converged && !(result.lambda[0] <= estimate.lambda1 * (1.0 + 1e-6))) {
        result = shift_invert_lanczos(inverse, mass, count, ncv, 0.0, 300);
        if (!result.converged) continue;
      }
    }
  }
  Vector& lambda = result.lambda;
  Modes modes;
  if (with_shapes || stiffness_root != nullptr) {
    modes.shapes = std::move(result.vectors);
    recover(modes.shapes);  // M-orthonormal, in the order of lambda
    fix_signs(modes.shapes);
  }
  if (stiffness_root != nullptr)
    for (int i = 0; i < count; ++i) {
      const Vector phi = modes.shapes.col(i);
      lambda[i] = (*stiffness_root * phi).squaredNorm() / phi.dot(true_mass * phi);
    }
  if (!with_shapes) modes.shapes.resize(0, 0);
  modes.omega.resize(count);
  for (int i = 0; i < count; ++i) {
    if (!(lambda[i] > 0.0) || !std::isfinite(lambda[i]))
      throw NumericalError("eigenvalue " + std::to_string(i + 1) + " is " +
                           format_number(lambda[i]) +
                           ": the stiffness matrix is singular or the mesh too fine for its "
                           "assembled form (use the stiffness root)");
    modes.omega[i] = std::sqrt(lambda[i]);
  }
  if (!std::is_sorted(modes.omega.begin(), modes.omega.end()))
    throw NumericalError("Lanczos returned unsorted frequencies");
  return modes;
}

}  // namespace

Modes lowest_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count,
                   bool with_shapes, const SparseMatrix* stiffness_root) {
  const Index n = stiffness.rows();
  if (count < 1 || count > n)
    throw std::invalid_argument("mode count " + std::to_string(count) + " outside [1, " +
                                std::to_string(n) + "]");
  // Spectra needs count < n; the dense path covers the rest.
  if (n <= dense_modal_limit || count >= n) return dense_modes(stiffness, mass, count, with_shapes);
  // A narrow band (the beams: b = 3) takes the band path: K, M and the factors in band form.
  const Index b = std::max(half_bandwidth(stiffness), half_bandwidth(mass));
  if (b <= max_band_bandwidth) {
    const Band k_band = to_band(stiffness, b), m_band = to_band(mass, b);
    const Band mass_factor = band_cholesky(m_band, nullptr, 0.0);
    const BandProduct mass_op(m_band);
    const IdentityProduct identity{n};
    const auto make_shifted = [&](double sigma) {
      return std::make_unique<StandardInverse<BandCholeskyInverse>>(
          mass_factor, std::make_unique<BandCholeskyInverse>(k_band, m_band, sigma));
    };
    // y = Uₘ φ: the shapes are φ = Uₘ⁻¹ y (back substitution on each column).
    const auto recover = [&](Matrix& vectors) {
      const std::vector<double> r = inverse_diagonal(mass_factor);
      for (Index c = 0; c < vectors.cols(); ++c) {
        double* y = vectors.col(c).data();
        for (Index j = n - 1; j >= 0; --j) {
          double sum = y[j];
          const Index top = std::min(b, n - 1 - j);
          for (Index d = top; d >= 1; --d) sum -= mass_factor.at(d, j + d) * y[j + d];
          y[j] = sum * r[static_cast<std::size_t>(j)];
        }
      }
    };
    if (stiffness_root != nullptr) {
      auto qr = std::make_unique<BandQrInverse>(*stiffness_root, b);
      if (qr->ok()) {
        StandardInverse<BandQrInverse> inverse(mass_factor, std::move(qr));
        return lanczos_modes(inverse, identity, make_shifted, count, with_shapes, stiffness_root,
                             recover, mass_op);
      }
    } else {
      StandardInverse<BandCholeskyInverse> inverse(
          mass_factor, std::make_unique<BandCholeskyInverse>(k_band, m_band, 0.0));
      return lanczos_modes(inverse, identity, make_shifted, count, with_shapes, nullptr, recover,
                           mass_op);
    }
  }
  const auto no_recovery = [](Matrix&) {};
  const auto make_shifted = [&](double sigma) {
    return std::make_unique<CholeskyInverse>(stiffness, mass, sigma);
  };
  if (stiffness_root != nullptr) {
    QrInverse inverse(*stiffness_root);
    return lanczos_modes(inverse, mass, make_shifted, count, with_shapes, stiffness_root,
                         no_recovery, mass);
  }
  CholeskyInverse inverse(stiffness, mass, 0.0);
  return lanczos_modes(inverse, mass, make_shifted, count, with_shapes, nullptr, no_recovery, mass);
}

Modes lowest_modes(const BeamStructure& beam, int count, bool with_shapes) {
  if (beam.n_dofs() <= dense_modal_limit)
    return lowest_modes(beam.stiffness(), beam.mass(), count, with_shapes);
  const SparseMatrix root = beam.stiffness_root();
  return lowest_modes(beam.stiffness(), beam.mass(), count, with_shapes, &root);
}

std::vector<double> lowest_circular_frequencies(const SparseMatrix& stiffness,
                                                const SparseMatrix& mass, int count) {
  return lowest_modes(stiffness, mass, count, false).omega;
}

double highest_circular_frequency(const SparseMatrix& stiffness, const SparseMatrix& mass) {
  const Index n = stiffness.rows();
  // The highest mode is a grid-scale oscillation, unaffected by cond(K); the dense limit here is
  // the one the stability bounds and growth guards were validated with.
  if (n <= 400) {
    const Matrix k = Matrix(stiffness), m = Matrix(mass);
    Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(k, m, Eigen::EigenvaluesOnly);
    return std::sqrt(solver.eigenvalues()[n - 1]);
  }
  Spectra::SparseSymMatProd<double> k_op(stiffness);
  Spectra::SparseCholesky<double> m_op(mass);
  Spectra::SymGEigsSolver<Spectra::SparseSymMatProd<double>, Spectra::SparseCholesky<double>,
                          Spectra::GEigsMode::Cholesky>
      eigs(k_op, m_op, 1, std::min<Index>(n, 20));
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-6);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw NumericalError("Lanczos did not converge for the highest frequency");
  return std::sqrt(eigs.eigenvalues()[0]);
}

std::vector<double> lowest_frequencies_hz(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                          int count) {
  std::vector<double> f = lowest_circular_frequencies(stiffness, mass, count);
  for (double& x : f) x /= 2.0 * M_PI;
  return f;
}

}  // namespace vbi
