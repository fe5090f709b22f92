#pragma once
/// \file
/// The lowest natural frequencies of K φ = ω² M φ.

#include <vector>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

/// The lowest `count` circular frequencies ω [rad/s], ascending.
/// Small systems (n <= 400) are solved densely; larger ones by Lanczos in shift-invert mode
/// (Spectra's SymGEigsShiftSolver, shift 0) with K factorised by CHOLMOD — one factorisation,
/// one back-substitution per Lanczos vector, so 10^5 DOFs take well under a second.
/// Throws std::invalid_argument if count < 1 or count > n.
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
