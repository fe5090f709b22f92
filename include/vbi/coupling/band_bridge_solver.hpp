#pragma once
/// \file
/// The band implementation of BridgeSolver (bridge_solver.hpp): M, K and the factor
/// A = Uᵀ D U in band form (linalg/band.hpp), so each product and solve is one contiguous stream
/// with no index arrays — at 10⁶ DOFs a step is memory-bound and this is the least it can read.
/// Every beam numbers its DOFs along the axis (b = 3 at any size) and takes this path.
///
/// Beside the BridgeSolver operations, the sweeps a fused time step drives
/// (band_bridge_solver_sweeps.cpp, docs/theory.md §4.8) for half-bandwidth 3: a step's force
/// product, predictor and forward sweep are one pass; its backward sweep another; the results are
/// bit for bit those of negated_forces() and solve() on the same inputs.

#include "vbi/coupling/bridge_solver.hpp"
#include "vbi/linalg/band.hpp"
#include "vbi/time/linear_predictor.hpp"

namespace vbi {

class BandBridgeSolver final : public BridgeSolver {
 public:
  /// `kernel`: the build of the fused step's first sweep (`automatic`: the widest this processor
  /// runs). Preconditions (PreconditionError): the matrices' half-bandwidth is at most
  /// max_band_bandwidth; this processor runs `kernel`.
  explicit BandBridgeSolver(const Bridge& bridge, SweepKernel kernel = SweepKernel::automatic);

  void apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const override;
  void subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                       VectorRef r) const override;
  void negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                      VectorRef r) const override;
  void solve(const double* rhs, double* solution, int n_rhs) override;
  void solve(const double* const* rhs, double* const* solution, int n_rhs) override;

  /// Whether the fused sweeps below are available (half-bandwidth 3).
  bool fused_sweeps() const { return factor_band().b() == 3; }
  /// The build forward_sweep() runs (never `automatic`).
  SweepKernel sweep_kernel() const { return sweep_kernel_; }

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

  /// The forward sweep Uᵀ w = rhs of 1–4 columns (after factorize). With `forces`, column 0's
  /// right-hand side is r = 0 − (M (0 + α ṽ) + K (ũ + β ṽ)) plus its point loads, ũ, ṽ
  /// predicted from the bridge's u, v, a row by row as the product reaches them (no vector of
  /// them is stored); without, every column is a point column.
  void forward_sweep(const LinearPredictor* forces, const double* u, const double* v,
                     const double* a, const SweepEntry* entries, int n_entries,
                     const SweepColumn* columns, int n_columns) const;
  /// The backward sweep D z = w, U y = z of 1–4 columns, in place.
  void backward_sweep(const SweepColumn* columns, int n_columns) const;

 private:
  /// The force product: r −= f, or r = 0 − f (`Overwrite`).
  template <bool Overwrite>
  void band_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r) const;
  void refactorize(const EffectiveCoefficients& c) override;
  void add_second_factor() override;
  /// The active factor (BridgeSolver::active_factor()).
  const Band& factor_band() const { return *factor_; }
  void factor_switched(const EffectiveCoefficients& c) override;

  double alpha_, beta_;  ///< Rayleigh coefficients [1/s], [s]
  SweepKernel sweep_kernel_;
  /// M and K by diagonals: the beam's own arrays (BeamStructure), not a copy — 64 B a DOF less
  /// at 10⁶ DOFs; `beam_` keeps them alive.
  std::shared_ptr<const BeamStructure> beam_;
  const BandDiagonals* mass_diagonals_ = nullptr;
  const BandDiagonals* stiffness_diagonals_ = nullptr;
  /// A = Uᵀ D U (band_ldlt_in_place; factorize): the first, and a second where two are kept.
  Band factor_bands_[2];
  Band* factor_ = &factor_bands_[0];  ///< the active one
};

}  // namespace vbi
