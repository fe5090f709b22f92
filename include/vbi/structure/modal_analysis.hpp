#pragma once
/// \file
/// The lowest natural modes of K φ = ω² M φ (docs/theory.md §2.3).

#include <vector>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

class BeamStructure;

/// The lowest modes of a structure.
struct Modes {
  std::vector<double> omega;  ///< circular frequencies ω [rad/s], ascending
  /// n_dofs × count, column i the mode shape of omega[i] over the free DOFs, M-normalised
  /// (φᵢᵀ M φᵢ = 1 [kg m² units of M], φᵢᵀ M φⱼ = 0), signed so that its largest-magnitude
  /// entry is positive. Empty unless the shapes were asked for.
  Matrix shapes;
};

/// The lowest `count` modes of K φ = ω² M φ (K and M symmetric positive definite).
///
/// Up to `dense_limit` DOFs the problem is solved densely (Eigen's generalised self-adjoint
/// solver); above, by Lanczos in shift-invert mode (Spectra), one factorisation of K and one pair
/// of triangular solves per Lanczos vector. The Krylov basis widens with the request and again
/// when a clustered spectrum (many equal spans) has not converged.
///
/// `stiffness_root`, if given, is a G with Gᵀ G = K (BeamStructure::stiffness_root). K⁻¹ is then
/// applied through the R of a sparse QR of G (SuiteSparseQR), not the Cholesky factor of K:
/// cond(G) = √cond(K), and cond(K) ~ (elements per span)⁴ exceeds 1/ε past ~10⁴ elements per
/// span, where the Cholesky path loses the lowest eigenvalues to round-off.
///
/// K and M with a half-bandwidth ≤ 8 (the beams: b = 3) take a band path: K, M and the factors
/// stored as bands, the R of G by Givens rotations, and Lanczos on the standard form
/// Uₘ (K − σM)⁻¹ Uₘᵀ (M = Uₘᵀ Uₘ) so that its inner products need no M products, by vbi's
/// thick-restart Lanczos (linalg/thick_restart_lanczos.hpp) instead of Spectra's, which repeats
/// its re-orthogonalisation rounds over the whole basis and reallocates its work vectors.
///
/// Throws std::invalid_argument if count < 1 or count > n; NumericalError if the solver fails
/// (K singular or not converged) — never returns a wrong frequency silently.
Modes lowest_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count,
                   bool with_shapes, const SparseMatrix* stiffness_root = nullptr);

/// The same for a beam, always through its stiffness root (accurate on any mesh).
Modes lowest_modes(const BeamStructure& beam, int count, bool with_shapes);

/// Systems up to this many DOFs are solved densely: around 100 DOFs the dense solver and Lanczos
/// cost about the same, and the dense one needs no shift and no convergence test.
constexpr Index dense_modal_limit = 100;

/// The lowest `count` circular frequencies ω [rad/s], ascending (lowest_modes without shapes).
std::vector<double> lowest_circular_frequencies(const SparseMatrix& stiffness,
                                                const SparseMatrix& mass, int count);

/// The same as frequencies f = ω/2π [Hz].
std::vector<double> lowest_frequencies_hz(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                          int count);

/// The highest circular frequency ω_max [rad/s] of K φ = ω² M φ (for stability limits of
/// conditionally stable integrators): dense for small systems, Lanczos on M's Cholesky factor
/// otherwise.
double highest_circular_frequency(const SparseMatrix& stiffness, const SparseMatrix& mass);

}  // namespace vbi
