#pragma once
/// \file
/// The constant bridge part of every coupled system, behind one interface: M and K with Rayleigh
/// damping C = αM + βK, the products (cm M + cc C + ck K) x and M a + C v + K u, and solves with
/// the effective matrix A = cm M + cc C + ck K. C is never stored: A = (cm + cc α) M + (ck + cc β)
/// K, and M a + C v + K u = M (a + α v) + K (u + β v), so a step reads two value arrays, not three.
///
/// A is symmetric positive definite and constant for a fixed step, so it is factorised once per
/// run (once per coefficient set: IDA changes cj now and then) — never in the time loop of the
/// fixed-step integrators. Bathe's composite scheme solves with two coefficient sets in turn:
/// keep_factorizations(2) keeps a factor for each. A refactorisation allocates nothing.
///
/// Three implementations, one file each, chosen by make_bridge_solver():
/// - BandBridgeSolver (band_bridge_solver.hpp): M, K and the factor A = Uᵀ D U in band form, for
///   matrices of half-bandwidth up to max_band_bandwidth — every beam (b = 3 at any size);
/// - CholmodBridgeSolver (cholmod_bridge_solver.hpp): the upper triangles on one shared sparsity
///   pattern and CHOLMOD's factor, for any pattern (and the reference the band path is tested
///   against);
/// - DenseInverseBridgeSolver (dense_inverse_bridge_solver.hpp): a small bridge's A⁻¹ kept densely
///   beside the factor of one of the two above, so that a point load's response is four of its
///   columns instead of a solve.

#include <memory>

#include "vbi/structure/bridge.hpp"
#include "vbi/time/second_order_system.hpp"

namespace vbi {

class BandBridgeSolver;

class BridgeSolver {
 public:
  virtual ~BridgeSolver() = default;
  BridgeSolver(const BridgeSolver&) = delete;
  BridgeSolver& operator=(const BridgeSolver&) = delete;

  Index n_dofs() const { return n_; }

  /// y = (cm M + cc C + ck K) x.
  virtual void apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const = 0;
  /// r −= M a + C v + K u (one pass over the matrices).
  virtual void subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                               VectorRef r) const = 0;
  /// r = 0 − (M a + C v + K u): subtract_forces on a zeroed r (the same bits), where an
  /// implementation can, without the zeroing pass.
  virtual void negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                              VectorRef r) const = 0;

  /// Makes the factor hold cm M + cc C + ck K, with a numeric refactorisation only if c differs
  /// from the last one (and, where two are kept, from the other kept one too). The comparison is
  /// here, inline: a step with the coefficients of the step before (every step of Wilson-θ and
  /// Newmark) costs no call. Throws NumericalError if that matrix is not positive definite (and
  /// refactorises again at the next call).
  void factorize(const EffectiveCoefficients& c) {
    if (c != active_for_) refactorize_for(c);
  }
  /// Keeps up to `count` factorisations (1 or 2; 2 from the call on, sizing the second factor
  /// now): factorize() then switches between the two sets last used without refactorising, and a
  /// third set replaces the one used longer ago.
  void keep_factorizations(int count);
  /// X = A⁻¹ B for n_rhs column-major right-hand sides (after factorize; X may be B only where
  /// solves_in_place()).
  virtual void solve(const double* rhs, double* solution, int n_rhs) = 0;
  /// The same for columns anywhere: solution[c] = A⁻¹ rhs[c] (solution[c] may be rhs[c] only
  /// where solves_in_place()).
  virtual void solve(const double* const* rhs, double* const* solution, int n_rhs) = 0;
  /// Whether a solve may write over its right-hand side and takes columns anywhere at the cost of
  /// one block: a caller may then solve straight into its destination (no copy in or out).
  bool solves_in_place() const { return solves_in_place_; }

  /// A⁻¹ (after factorize) where the solver keeps it densely, else nullptr.
  const Matrix* dense_inverse() const { return dense_inverse_; }
  /// Whether it keeps A⁻¹ densely (from the first factorize on).
  virtual bool keeps_dense_inverse() const { return false; }
  /// The band implementation whose products and solves these are (this solver, or the one a
  /// dense inverse is formed from), or nullptr. Its class is final: a caller that holds it calls
  /// its operations without a virtual call; its sweeps are the fused time step's.
  BandBridgeSolver* band() { return band_; }
  const BandBridgeSolver* band() const { return band_; }

  /// Numeric factorisations made so far.
  long n_factorizations() const { return n_factorizations_; }

 protected:
  /// `band`: the band implementation of the products and solves, if there is one (band()).
  BridgeSolver(Index n_dofs, bool solves_in_place, BandBridgeSolver* band)
      : n_(n_dofs), solves_in_place_(solves_in_place), band_(band) {}
  /// Makes the factor active_factor() hold cm M + cc C + ck K for coefficients other than the
  /// ones it held.
  virtual void refactorize(const EffectiveCoefficients& c) = 0;
  /// Sizes a second factor (slot 1) beside the first, so that refactorize() may write either.
  virtual void add_second_factor() = 0;
  /// factorize() made the other kept factor active without refactorising: a solver that holds
  /// more than its factor for it (a dense inverse, a wrapped solver) follows.
  virtual void factor_switched(const EffectiveCoefficients& c) { (void)c; }
  /// The factor (0 or 1) that solves read and refactorize() writes.
  int active_factor() const { return active_; }
  /// What dense_inverse() returns (an implementation that keeps A⁻¹).
  void set_dense_inverse(const Matrix* inverse) { dense_inverse_ = inverse; }

 private:
  void refactorize_for(const EffectiveCoefficients& c);

  Index n_;
  bool solves_in_place_;
  BandBridgeSolver* band_;
  const Matrix* dense_inverse_ = nullptr;
  /// The coefficients each factor holds ({-1, -1, -1}: none yet), and a copy of the active
  /// one's for factorize()'s inline test (one comparison with a member, as with one factor).
  EffectiveCoefficients factorized_for_[2] = {{-1.0, -1.0, -1.0}, {-1.0, -1.0, -1.0}};
  EffectiveCoefficients active_for_{-1.0, -1.0, -1.0};
  int active_ = 0;
  int kept_ = 1;  ///< factorisations kept
  long n_factorizations_ = 0;
};

/// The build of the fused step's first sweep (BandBridgeSolver::forward_sweep with forces): one
/// kernel compiled for the baseline x86-64 processor (SSE2), for AVX2 and for AVX-512, all giving
/// the same bits. `automatic` takes the widest this processor runs. Each solver holds its own
/// choice (a value fixed at construction), so solvers on different threads never share one.
enum class SweepKernel { automatic, sse2, avx2, avx512 };
/// Whether this processor (and its operating system) runs the kernel; `automatic` always.
bool runs_sweep_kernel(SweepKernel kernel);
/// The widest kernel this processor runs (never `automatic`).
SweepKernel widest_sweep_kernel();

struct BridgeSolverOptions {
  /// `automatic`: the band solver when the matrices' half-bandwidth is at most
  /// max_band_bandwidth, else CHOLMOD; `band` (PreconditionError for a wider band) or `cholmod`
  /// whatever the pattern (the reference the band path is tested and measured against).
  enum class Factor { automatic, band, cholmod };
  Factor factor = Factor::automatic;
  /// Bridges up to this many DOFs keep A⁻¹ densely (DenseInverseBridgeSolver; 0: none).
  Index dense_inverse_limit = 96;
  SweepKernel sweep_kernel = SweepKernel::automatic;  ///< of a band solver
};

/// The solver for `bridge` with these options (it keeps what it reads of the bridge).
std::unique_ptr<BridgeSolver> make_bridge_solver(const Bridge& bridge,
                                                 const BridgeSolverOptions& options = {});

}  // namespace vbi
