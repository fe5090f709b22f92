#pragma once
/// \file
/// The largest-magnitude eigenpairs of a symmetric operator by thick-restart Lanczos (Wu and
/// Simon, SIAM J. Matrix Anal. Appl. 22, 2000) with full re-orthogonalisation, in the Euclidean
/// inner product: what the modal analysis's shift-invert step needs once the eigenproblem is in
/// standard form (docs/theory.md §2.3).
///
/// Why not Spectra here: at 10⁶ DOFs a Lanczos step is a handful of streaming passes, and the
/// passes over the basis decide the time. Spectra's Lanczos re-orthogonalises until
/// |Vᵀf| ≤ ε ‖f‖, which in floating point takes up to five classical Gram–Schmidt rounds a step
/// (each two passes over the basis), and it allocates its work vectors and the restart product
/// anew each time (page faults on 10⁸-byte blocks). Two rounds are enough ("twice is enough",
/// Giraud et al. 2005); here they cost three passes (the second round's projection is fused
/// into the first round's update, row block by row block, while the block is in cache), and all
/// storage is allocated once. Measured in benchmarks/README.md ("Thick-restart Lanczos").

#include <functional>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

/// y = A x for a symmetric A of order n (x and y do not alias).
using SymmetricOperator = std::function<void(const double* x, double* y)>;

struct LanczosOptions {
  int count = 1;           ///< wanted eigenpairs (largest |θ|), 1 ≤ count < basis_size
  Index basis_size = 20;   ///< Krylov basis vectors kept (m), count < m ≤ n
  int max_restarts = 300;  ///< restarts before giving up (not converged)
  double tolerance = 1e-10;  ///< converged when ‖A y − θ y‖ ≤ tolerance |θ| for each wanted pair
};

struct LanczosEigenpairs {
  bool converged = false;
  Vector values;          ///< the `count` eigenvalues of largest magnitude, by descending |θ|
  Matrix vectors;         ///< n × count, orthonormal, column i for values[i]
  long n_operations = 0;  ///< applications of A
  int n_restarts = 0;
};

/// The `options.count` eigenpairs of largest magnitude of the symmetric operator `a` of order
/// n. The start vector is deterministic (the same run gives the same bits). Throws
/// std::invalid_argument if count or basis_size are outside their ranges. A run that has not
/// converged after max_restarts returns converged = false (values and vectors empty).
LanczosEigenpairs largest_eigenpairs(Index n, const SymmetricOperator& a,
                                     const LanczosOptions& options);

}  // namespace vbi
