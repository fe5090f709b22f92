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
/// time loop of Wilson-θ or Newmark. A refactorisation allocates nothing.
///
/// Two storage paths, chosen by the matrices' half-bandwidth b. Every beam numbers its DOFs along
/// the axis (b = 3 at any size) and takes the band path: M, K and the factor A = Uᵀ D U in band
/// form (linalg/band.hpp), so each product and solve is one contiguous stream
/// with no index arrays — at 10⁶ DOFs the step is memory-bound and this is the least it can read.
/// A wider pattern (b > max_band_bandwidth) keeps the general path: the upper triangles on one
/// shared sparsity pattern and CHOLMOD's factor (supernodal where CHOLMOD finds it pays).

#include "vbi/linalg/band.hpp"
#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/time/second_order_system.hpp"

namespace vbi {

class BridgeOperator {
 public:
  /// `automatic`: the band path when the half-bandwidth allows it; `general`: CHOLMOD whatever
  /// the pattern (the reference the band path is tested and measured against).
  enum class Storage { automatic, general };
  explicit BridgeOperator(const Bridge& bridge, Storage storage = Storage::automatic);

  Index n_dofs() const { return n_; }

  /// y = (cm M + cc C + ck K) x.
  void apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const;

  /// r −= M a + C v + K u (one pass over the matrices).
  void subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r) const;
  /// r = 0 − (M a + C v + K u): subtract_forces on a zeroed r, without the zeroing pass (the
  /// same bits).
  void negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r) const;

  /// Makes the factor hold cm M + cc C + ck K (numeric refactorisation only if c changed).
  /// Throws NumericalError if that matrix is not positive definite.
  void factorize(const EffectiveCoefficients& c);

  /// X = A⁻¹ B for n_rhs column-major right-hand sides (after factorize; X may be B).
  void solve(const double* rhs, double* solution, int n_rhs);
  /// The same for columns anywhere: solution[c] = A⁻¹ rhs[c] (solution[c] may be rhs[c]).
  void solve(const double* const* rhs, double* const* solution, int n_rhs);

  /// Bridges up to this many DOFs also keep A⁻¹ densely (n solves per factorisation): a point
  /// load's response A⁻¹ N(x) is then four of its columns, and the Schur block of the coupled
  /// solve four entries of it a wheel pair, not a solve.
  static constexpr Index dense_inverse_limit = 96;

  /// A⁻¹ (after factorize) when this bridge keeps it densely (n_dofs() <= dense_inverse_limit),
  /// else nullptr.
  const Matrix* dense_inverse() const { return inverse_.size() != 0 ? &inverse_ : nullptr; }

  /// Whether the band path is taken (half-bandwidth <= max_band_bandwidth).
  bool banded() const { return banded_; }

  long n_factorizations() const { return n_factorizations_; }

 private:
  /// The band path's force product: r −= f, or r = 0 − f (`Overwrite`).
  template <bool Overwrite>
  void band_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r) const;

  Index n_;
  double alpha_, beta_;  ///< Rayleigh coefficients [1/s], [s]
  long n_factorizations_ = 0;
  EffectiveCoefficients factorized_for_{-1.0, -1.0, -1.0};
  Matrix inverse_;  ///< A⁻¹ when n_dofs() <= dense_inverse_limit (else empty)

  // Band path.
  bool banded_ = false;
  /// M and K by diagonals: the beam's own arrays (BeamStructure), not a copy — 64 B a DOF less
  /// at 10⁶ DOFs; `beam_` keeps them alive.
  std::shared_ptr<const BeamStructure> beam_;
  const BandDiagonals* mass_diagonals_ = nullptr;
  const BandDiagonals* stiffness_diagonals_ = nullptr;
  Band factor_band_;  ///< A = Uᵀ D U (band_ldlt_in_place; factorize)

  // General path.
  SparseMatrix pattern_;     ///< upper triangle of the effective matrix; values: factorize()
  Vector mass_, stiffness_;  ///< upper-triangle values on pattern_'s nonzeros
  CholmodFactor factor_;
};

}  // namespace vbi
