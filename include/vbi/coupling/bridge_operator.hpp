#pragma once
/// \file
/// The constant bridge part of every coupled system: M and K on one shared sparsity pattern with
/// Rayleigh damping C = αM + βK, the fused products (cm M + cc C + ck K) x, and the CHOLMOD
/// factor of the effective matrix. C is never stored: (cm M + cc C + ck K) = (cm + cc α) M +
/// (ck + cc β) K, and M a + C v + K u = M (a + α v) + K (u + β v), so a step reads two value
/// arrays, not three. Only the upper triangles are stored (CHOLMOD reads no more): half the
/// memory and half the memory traffic of the products of full symmetric storage.
///
/// The effective matrix is symmetric positive definite and constant for a fixed step, so it is
/// factorised once per run (once per coefficient set: IDA changes cj now and then) — never in the
/// time loop of Wilson-θ or Newmark. Values are combined on the shared pattern in place, so a
/// refactorisation allocates nothing either.

#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/time/second_order_system.hpp"

namespace vbi {

class BridgeOperator {
 public:
  explicit BridgeOperator(const Bridge& bridge);

  Index n_dofs() const { return pattern_.rows(); }

  /// y = (cm M + cc C + ck K) x.
  void apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const;

  /// r −= M a + C v + K u (one pass over the pattern).
  void subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r) const;

  /// Makes the factor hold cm M + cc C + ck K (numeric refactorisation only if c changed).
  void factorize(const EffectiveCoefficients& c);

  /// X = A⁻¹ B for n_rhs column-major right-hand sides (after factorize).
  void solve(const double* rhs, double* solution, int n_rhs);

  /// Bridges up to this many DOFs also keep A⁻¹ densely (computed from the CHOLMOD factor, n
  /// back-substitutions per factorisation) and solve by one dense product: for the seed bridge
  /// (40 DOFs) that is ~5× fewer instructions than CHOLMOD's sparse triangular solves with their
  /// per-call overhead (callgrind), and the factorisation still happens once per run.
  static constexpr Index dense_inverse_limit = 96;

  /// A⁻¹ (after factorize) when this bridge keeps it densely (n_dofs() <= dense_inverse_limit),
  /// else nullptr: a point load's response A⁻¹ N(x) is then four of its columns, not a solve.
  const Matrix* dense_inverse() const { return inverse_.size() != 0 ? &inverse_ : nullptr; }

  long n_factorizations() const { return factor_.n_numeric_factorizations(); }

 private:
  SparseMatrix pattern_;     ///< upper triangle of the effective matrix; values: factorize()
  Vector mass_, stiffness_;  ///< upper-triangle values on pattern_'s nonzeros
  double alpha_, beta_;      ///< Rayleigh coefficients [1/s], [s]
  CholmodFactor factor_;
  Matrix inverse_;  ///< A⁻¹ when n_dofs() <= dense_inverse_limit (else empty)
  EffectiveCoefficients factorized_for_{-1.0, -1.0, -1.0};
};

}  // namespace vbi
