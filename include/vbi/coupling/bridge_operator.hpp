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
#include "vbi/time/fused_step.hpp"
#include "vbi/time/second_order_system.hpp"

namespace vbi {

/// The builds of the fused step's first sweep (BridgeOperator::forward_sweep with forces): one
/// kernel compiled for the baseline x86-64 processor (SSE2), for AVX2 and for AVX-512, all giving
/// the same bits. `automatic` takes the widest this processor runs. Each operator holds its own
/// choice (a value fixed at construction), so operators on different threads never share one.
enum class SweepKernel { automatic, sse2, avx2, avx512 };
/// Whether this processor (and its operating system) runs the kernel; `automatic` always.
bool runs_sweep_kernel(SweepKernel kernel);
/// The widest kernel this processor runs (never `automatic`).
SweepKernel widest_sweep_kernel();

class BridgeOperator {
 public:
  /// `automatic`: the band path when the half-bandwidth allows it; `general`: CHOLMOD whatever
  /// the pattern (the reference the band path is tested and measured against).
  enum class Storage { automatic, general };
  /// `kernel`: the build of the fused step's first sweep (`automatic`: the widest this processor
  /// runs). Precondition (PreconditionError): this processor runs it.
  explicit BridgeOperator(const Bridge& bridge, Storage storage = Storage::automatic,
                          SweepKernel kernel = SweepKernel::automatic);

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

  // The sweeps of a fused time step (bridge_operator_sweeps.cpp): the band path with
  // half-bandwidth 3 (every beam), after factorize(). A step's force product, predictor and
  // forward sweep are one pass; its backward sweep another; the results are bit for bit those of
  // negated_forces() and solve() on the same inputs.

  /// Whether the fused sweeps below are available (the band path, half-bandwidth 3).
  bool fused_sweeps() const { return banded_ && factor_band_.b() == 3; }

  /// A column of a sweep: `y` holds n entries, the forward result, then the solution in place.
  /// A point column (zero but for a few entries, the first at row `start`) is exactly +0 on the
  /// forward sweep's rows below `start`: they are not written, and the backward sweep reads them
  /// as +0 (the bits the full sweep gives).
  struct SweepColumn {
    double* y = nullptr;
    Index start = 0;
  };
  /// An entry of a sweep's right-hand side at `row`: of a point column (`column` >= 1 in a
  /// sweep with forces, any column without), its value; of the force column (0), a point load
  /// added to r after the product. Given sorted by row; loads on one row are added in order.
  struct SweepEntry {
    Index row = 0;
    int column = 0;
    double value = 0.0;
  };

  /// The forward sweep Uᵀ w = rhs of 1–4 columns. With `forces`, column 0's right-hand side is
  /// r = 0 − (M (0 + α ṽ) + K (ũ + β ṽ)) plus its point loads, ũ, ṽ predicted from the bridge's
  /// u, v, a row by row as the product reaches them (no vector of them is stored); without, every
  /// column is a point column.
  void forward_sweep(const LinearPredictor* forces, const double* u, const double* v,
                     const double* a, const SweepEntry* entries, int n_entries,
                     const SweepColumn* columns, int n_columns) const;
  /// The backward sweep D z = w, U y = z of 1–4 columns, in place.
  void backward_sweep(const SweepColumn* columns, int n_columns) const;

  long n_factorizations() const { return n_factorizations_; }
  /// The build forward_sweep() runs (never `automatic`).
  SweepKernel sweep_kernel() const { return sweep_kernel_; }

 private:
  /// The band path's force product: r −= f, or r = 0 − f (`Overwrite`).
  template <bool Overwrite>
  void band_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r) const;

  Index n_;
  double alpha_, beta_;  ///< Rayleigh coefficients [1/s], [s]
  long n_factorizations_ = 0;
  SweepKernel sweep_kernel_;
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
