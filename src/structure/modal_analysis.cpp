#include "vbi/structure/modal_analysis.hpp"

#include <SuiteSparseQR.hpp>
#include <Spectra/MatOp/SparseCholesky.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/linalg/cholmod_factor.hpp"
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
      const SuiteSparse_long rank = SuiteSparseQR<double>(
          SPQR_ORDERING_DEFAULT, SPQR_NO_TOL, static_cast<SuiteSparse_long>(n_), &view, &r_,
          &permutation_, &common_);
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
  ~QrInverse() {
    cholmod_l_free_sparse(&r_, &common_);
    if (permutation_ != nullptr)
      cholmod_l_free(static_cast<size_t>(n_), sizeof(SuiteSparse_long), permutation_, &common_);
    cholmod_l_finish(&common_);
  }
  QrInverse(const QrInverse&) = delete;
  QrInverse& operator=(const QrInverse&) = delete;

  Index rows() const { return n_; }
  Index cols() const { return n_; }
  void set_shift(const Scalar& sigma) { assert(sigma == 0.0), (void)sigma; }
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

template <class Inverse>
LanczosResult shift_invert_lanczos(Inverse& inverse, const SparseMatrix& mass, int count,
                                   Index ncv, double sigma, int max_restarts) {
  Spectra::SparseSymMatProd<double> mass_op(mass);
  Spectra::SymGEigsShiftSolver<Inverse, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigs(inverse, mass_op, count, ncv, sigma);
  eigs.init();
  // Relative tolerance on the Ritz residuals; the eigenvalues are accurate to about its square.
  eigs.compute(Spectra::SortRule::LargestMagn, max_restarts, 1e-10);
  LanczosResult result;
  if (eigs.info() != Spectra::CompInfo::Successful) return result;
  result.converged = true;
  // Spectra sorts the back-transformed λ = σ + 1/ν largest first: reverse to ascending.
  result.lambda = eigs.eigenvalues().reverse();
  result.vectors = eigs.eigenvectors().rowwise().reverse();
  return result;
}

/// An upper bound of the lowest eigenvalue λ₁ = ω₁², close to it: the smallest Ritz value of
/// `steps` plain (three-term, unrestarted) Lanczos steps on K⁻¹M in the M inner product. The
/// extreme Ritz value converges fast in value even inside a cluster, where the vectors do not.
struct LowestEstimate {
  double lambda1;  ///< ≥ λ₁, close to it [1/s²]
  double ratio;    ///< λ̃₂/λ̃₁ (≥ 1): near 1 for a clustered spectrum
};

template <class Inverse>
LowestEstimate lowest_eigenvalue_estimate(const Inverse& inverse, const SparseMatrix& mass,
                                          int steps) {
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
  for (Index i = m - 2; i >= 0 && nu[m - 1] - nu[i] < 1e-6 * nu[m - 1]; --i) second = i ? nu[i - 1] : 0.0;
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
template <class Inverse>
Modes lanczos_modes(Inverse& inverse, const SparseMatrix& stiffness, const SparseMatrix& mass,
                    int count, bool with_shapes, const SparseMatrix* stiffness_root) {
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
    for (double delta = 1e-3; !result.converged; delta *= 4.0) {
      if (delta > 0.5)
        throw NumericalError("Lanczos eigen-solver did not converge for " +
                             std::to_string(count) + " modes of " + std::to_string(n) + " DOFs");
      const double sigma = estimate.lambda1 * (1.0 - delta);
      std::unique_ptr<CholeskyInverse> shifted;
      try {
        shifted = std::make_unique<CholeskyInverse>(stiffness, mass, sigma);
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
    modes.shapes = std::move(result.vectors);  // M-orthonormal, in the order of lambda
    fix_signs(modes.shapes);
  }
  if (stiffness_root != nullptr)
    for (int i = 0; i < count; ++i) {
      const auto phi = modes.shapes.col(i);
      lambda[i] = (*stiffness_root * phi).squaredNorm() / phi.dot(mass * phi);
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
  if (stiffness_root != nullptr) {
    QrInverse inverse(*stiffness_root);
    return lanczos_modes(inverse, stiffness, mass, count, with_shapes, stiffness_root);
  }
  CholeskyInverse inverse(stiffness, mass, 0.0);
  return lanczos_modes(inverse, stiffness, mass, count, with_shapes, nullptr);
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
