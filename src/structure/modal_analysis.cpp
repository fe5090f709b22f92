#include "vbi/structure/modal_analysis.hpp"

#include <Spectra/MatOp/SparseCholesky.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "modal_operators.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/memory_policy.hpp"
#include "vbi/linalg/band.hpp"
#include "vbi/linalg/thick_restart_lanczos.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {
namespace {

using namespace modal_operators;  // the Lanczos operators (modal_operators.hpp)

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
  // The basis is the run's largest block: the holes the factors and vectors freed before it
  // left in the heap go back to the system first (core/memory_policy.hpp). Only for large
  // bases: the pages are faulted in again when reused, ~5 % of a repeated 10⁵-DOF analysis.
  if (static_cast<double>(identity.n) * static_cast<double>(ncv) * sizeof(double) >= 32e6)
    release_free_memory();
  LanczosOptions options;
  options.count = count;
  options.basis_size = ncv;
  options.max_restarts = max_restarts;
  options.tolerance = 1e-10;  // as for Spectra above
  LanczosEigenpairs pairs = largest_eigenpairs(
      identity.n, [&](const double* x, double* y) { inverse.perform_op(x, y); }, options);
  LanczosResult result;
  if (!pairs.converged) return result;
  // ν = 1/(λ − σ): λ = σ + 1/ν, ascending. Column i of the result is column order[i] of the
  // Ritz vectors; Eigen applies a permutation to the matrix it multiplies in place.
  Eigen::PermutationMatrix<Eigen::Dynamic> order(count);
  std::iota(order.indices().data(), order.indices().data() + count, 0);
  const auto lambda_of = [&](int i) { return sigma + 1.0 / pairs.values[i]; };
  std::stable_sort(order.indices().data(), order.indices().data() + count,
                   [&](int p, int q) { return lambda_of(p) < lambda_of(q); });
  result.lambda.resize(count);
  for (int i = 0; i < count; ++i) result.lambda[i] = lambda_of(order.indices()[i]);
  result.vectors = std::move(pairs.vectors);
  result.vectors = result.vectors * order;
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
/// large terms, so it is accurate to ~1e-11 there (the modal tests compare it with the exact
/// single-span frequencies).
///
/// σ = 0 first, with a basis of 2·count + 1 vectors (at least 14: the basis is the largest block
/// of a 10⁶-DOF analysis, docs/theory.md §2.2.1): that converges in a few
/// restarts when the wanted frequencies are well separated. Many equal spans cluster them (N
/// spans: N modes in one narrow band, the lowest ten within ~10⁻³ of each other for N = 1000),
/// and a restarted Lanczos at σ = 0 then crawls (its speed depends on the gaps relative to the
/// whole spectrum). If σ = 0 has not converged after a few restarts, the shift moves just below
/// ω₁²: σ = λ̃₁ (1 − δ) from a Lanczos estimate λ̃₁ ≥ λ₁, so that 1/(λ − σ) spreads the cluster
/// over a wide range. δ starts at 10⁻³ and grows ×4 while K − σM is not positive definite
/// (σ above λ₁), which CHOLMOD's Cholesky detects.
/// `recover` maps the Lanczos vectors (in place) to mode shapes, M-orthonormal; `true_mass`
/// is M (the Rayleigh quotients). The general path: `mass` is M and `recover` nothing.
///
/// `unshifted` is the σ = 0 operator and `remake_unshifted` builds it again: it is released while
/// a shifted factor takes its place, so that at 10⁶ DOFs only one factor of the stiffness is held
/// beside the Lanczos basis. `root_product` gives G φ for the Rayleigh quotients (empty: none).
template <class Inverse, class RemakeUnshifted, class Mass, class MakeShifted, class Recover,
          class TrueMass>
Modes lanczos_modes(std::unique_ptr<Inverse> unshifted, const RemakeUnshifted& remake_unshifted,
                    const Mass& mass, const MakeShifted& make_shifted, int count, bool with_shapes,
                    const std::function<Vector(const Vector&)>& root_product,
                    const Recover& recover, const TrueMass& true_mass) {
  const Index n = mass.rows();
  const Index ncv = std::min<Index>(n, std::max<Index>(2 * count + 1, 14));
  // 40 plain Lanczos steps tell a clustered spectrum (λ₂ < 1.5 λ₁: three or more nearly equal
  // spans) from a separated one before any restarted run is spent on it.
  const LowestEstimate estimate = lowest_eigenvalue_estimate(*unshifted, mass, 40);
  LanczosResult result;
  if (estimate.ratio > 1.5) {
    result = shift_invert_lanczos(*unshifted, mass, count, ncv, 0.0, 50);
  }
  if (!result.converged) {
    unshifted.reset();  // the shifted factors below take its memory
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
        shifted.reset();
        if (!unshifted) unshifted = remake_unshifted();
        result = shift_invert_lanczos(*unshifted, mass, count, ncv, 0.0, 300);
        if (!result.converged) continue;
      }
    }
  }
  Vector& lambda = result.lambda;
  Modes modes;
  unshifted.reset();
  if (with_shapes || root_product) {
    modes.shapes = std::move(result.vectors);
    recover(modes.shapes);  // M-orthonormal, in the order of lambda
    fix_signs(modes.shapes);
  }
  if (root_product)
    for (int i = 0; i < count; ++i) {
      const Vector phi = modes.shapes.col(i);
      lambda[i] = root_product(phi).squaredNorm() / phi.dot(true_mass * phi);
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

/// The band path (half-bandwidth ≤ max_band_bandwidth): M = Uₘᵀ Uₘ and the standard form
/// (docs/theory.md §2.2.1), K⁻¹ through the band R of the stiffness root when `make_root` is
/// given, K's band Cholesky otherwise. Nothing when G has a row wider than the band (the caller
/// takes the general path).
std::optional<Modes> band_modes(const BandDiagonals& k_band, const BandDiagonals& m_band, int count,
                                bool with_shapes, const std::function<SparseMatrix()>& make_root,
                                const std::function<Vector(const Vector&)>& root_product) {
  const Index n = m_band.n(), b = m_band.b();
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
  if (make_root) {
    // G lives only while its R is formed.
    const auto make_inverse = [&]() -> std::unique_ptr<StandardInverse<BandQrInverse>> {
      auto qr = std::make_unique<BandQrInverse>(make_root(), b);
      if (!qr->ok()) return nullptr;
      return std::make_unique<StandardInverse<BandQrInverse>>(mass_factor, std::move(qr));
    };
    auto inverse = make_inverse();
    if (!inverse) return std::nullopt;
    return lanczos_modes(std::move(inverse), make_inverse, identity, make_shifted, count,
                         with_shapes, root_product, recover, mass_op);
  }
  const auto make_inverse = [&] {
    return std::make_unique<StandardInverse<BandCholeskyInverse>>(
        mass_factor, std::make_unique<BandCholeskyInverse>(k_band, m_band, 0.0));
  };
  return lanczos_modes(make_inverse(), make_inverse, identity, make_shifted, count, with_shapes, {},
                       recover, mass_op);
}

Modes general_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count,
                    bool with_shapes, const SparseMatrix* stiffness_root);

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
    std::function<SparseMatrix()> make_root;
    std::function<Vector(const Vector&)> root_product;
    if (stiffness_root != nullptr) {
      make_root = [stiffness_root] { return *stiffness_root; };
      root_product = [stiffness_root](const Vector& phi) { return Vector(*stiffness_root * phi); };
    }
    std::optional<Modes> modes =
        band_modes(BandDiagonals(to_band(stiffness, b)), BandDiagonals(to_band(mass, b)), count,
                   with_shapes, make_root, root_product);
    if (modes) return std::move(*modes);
  }
  return general_modes(stiffness, mass, count, with_shapes, stiffness_root);
}

namespace {

Modes general_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count,
                    bool with_shapes, const SparseMatrix* stiffness_root) {
  const auto no_recovery = [](Matrix&) {};
  const auto make_shifted = [&](double sigma) {
    return std::make_unique<CholeskyInverse>(stiffness, mass, sigma);
  };
  if (stiffness_root != nullptr) {
    const auto make_inverse = [&] { return std::make_unique<QrInverse>(*stiffness_root); };
    return lanczos_modes(
        make_inverse(), make_inverse, mass, make_shifted, count, with_shapes,
        [stiffness_root](const Vector& phi) { return Vector(*stiffness_root * phi); }, no_recovery,
        mass);
  }
  const auto make_inverse = [&] { return std::make_unique<CholeskyInverse>(stiffness, mass, 0.0); };
  return lanczos_modes(make_inverse(), make_inverse, mass, make_shifted, count, with_shapes, {},
                       no_recovery, mass);
}

}  // namespace

Modes lowest_modes(const BeamStructure& beam, int count, bool with_shapes) {
  const Index n = beam.n_dofs();
  if (n <= dense_modal_limit || count >= n)
    return lowest_modes(beam.stiffness(), beam.mass(), count, with_shapes);
  if (count < 1)
    throw std::invalid_argument("mode count " + std::to_string(count) + " outside [1, " +
                                std::to_string(n) + "]");
  // The beam's own bands, G assembled only while its R is formed and G φ element by element for
  // the Rayleigh quotients: no sparse K, M or G beside the Lanczos basis (the peak memory of a
  // 10⁶-DOF bridge).
  if (beam.mass_band().b() <= max_band_bandwidth) {
    std::optional<Modes> modes = band_modes(
        beam.stiffness_band(), beam.mass_band(), count, with_shapes,
        [&beam] { return beam.stiffness_root(); },
        [&beam](const Vector& phi) { return beam.stiffness_root_product(phi); });
    if (modes) return std::move(*modes);
  }
  const SparseMatrix root = beam.stiffness_root();
  return general_modes(beam.stiffness(), beam.mass(), count, with_shapes, &root);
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
