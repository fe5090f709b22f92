#include "vbi/coupling/band_bridge_solver.hpp"

#include <algorithm>
#include <string>

#include "../linalg/double_pair.hpp"
#include "band_force_rows.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

/// r −= M w1 + K w2 for symmetric band matrices held by diagonals (BandDiagonals), half-bandwidth
/// b (B = b, or 0 for any b), with w1 = a + αv and w2 = u + βv. Row i is
///   diagonal + Σ_{d=1..b} (M_d[i−d] w1[i−d] + K_d[i−d] w2[i−d] + M_d[i] w1[i+d] + K_d[i] w2[i+d]),
/// added in that order; away from the ends every access is contiguous in i, so rows go in pairs
/// (DoublePair), the first and last b rows one at a time with only their terms. Rows go in blocks;
/// a block's w (with b rows of margin on each side) is formed in a stack buffer that stays in L1,
/// so at 10⁶ DOFs w is never written to memory: one stream of M, K, u, v, a and r. `Overwrite`:
/// r = 0 − (M w1 + K w2), r not read (the difference from 0, not a negation: the same bits as on
/// a zeroed r, −0 included).
template <int B, bool Overwrite>
void subtract_band_forces(const BandDiagonals& m, const BandDiagonals& k, double alpha, double beta,
                          const double* __restrict u, const double* __restrict v,
                          const double* __restrict a, double* __restrict r) {
  constexpr Index block = 512;
  const Index n = m.n(), b = B > 0 ? B : m.b();
  double w1_buffer[block + 2 * max_band_bandwidth], w2_buffer[block + 2 * max_band_bandwidth];
  const double* md[max_band_bandwidth + 1] = {};
  const double* kd[max_band_bandwidth + 1] = {};
  for (Index d = 0; d <= b; ++d) {
    md[d] = m.diagonal(d);
    kd[d] = k.diagonal(d);
  }
  for (Index i0 = 0; i0 < n; i0 += block) {
    const Index i1 = std::min(n, i0 + block);
    const Index first = std::max<Index>(0, i0 - b), last = std::min(n, i1 + b);
    // w[i] lives at buffer[i − i0 + b].
    double* __restrict w1 = w1_buffer + b - i0;
    double* __restrict w2 = w2_buffer + b - i0;
    for (Index i = first; i < last; ++i) {
      w1[i] = a[i] + alpha * v[i];
      w2[i] = u[i] + beta * v[i];
    }
    const auto one_row = [&](Index i) {
      r[i] = (Overwrite ? 0.0 : r[i]) - band_force_row(md, kd, w1, w2, i, n, b);
    };
    const Index interior_begin = std::max(i0, b),
                interior_end = std::max(interior_begin, std::min(i1, n - b));
    for (Index i = i0; i < std::min(i1, interior_begin); ++i) one_row(i);
    Index i = interior_begin;
    for (; i + 2 <= interior_end; i += 2) {
      const DoublePair sum = band_force_pair(md, kd, w1, w2, i, b);
      store_pair(r + i, (Overwrite ? DoublePair{0.0, 0.0} : load_pair(r + i)) - sum);
    }
    for (; i < i1; ++i) one_row(i);
  }
}

}  // namespace

BandBridgeSolver::BandBridgeSolver(const Bridge& bridge, SweepKernel kernel)
    : BridgeSolver(bridge.n_dofs(), true, this),
      alpha_(bridge.rayleigh().alpha),
      beta_(bridge.rayleigh().beta),
      sweep_kernel_(kernel == SweepKernel::automatic ? widest_sweep_kernel() : kernel),
      beam_(bridge.shared_beam()),
      mass_diagonals_(&beam_->mass_band()),
      stiffness_diagonals_(&beam_->stiffness_band()) {
  // The beam's own bands (BeamStructure): M and K share its half-bandwidth.
  const Index b = mass_diagonals_->b();
  if (b > max_band_bandwidth)
    throw PreconditionError("BandBridgeSolver", "half-bandwidth " + std::to_string(b),
                            "the band path takes at most " + std::to_string(max_band_bandwidth));
  if (!runs_sweep_kernel(kernel))
    throw PreconditionError("BandBridgeSolver", kernel == SweepKernel::avx512 ? "avx512" : "avx2",
                            "this processor does not run that build of the sweep");
  factor_bands_[0] = Band(n_dofs(), b);
}

void BandBridgeSolver::add_second_factor() {
  factor_bands_[1] = Band(n_dofs(), factor_bands_[0].b());
}

void BandBridgeSolver::factor_switched(const EffectiveCoefficients&) {
  factor_ = &factor_bands_[active_factor()];
}

void BandBridgeSolver::apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const {
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
  // y = cm M x + ck K x, row by row: the terms below the diagonal first, then those above.
  const Index n = n_dofs(), b = mass_diagonals_->b();
  const BandDiagonals& m = *mass_diagonals_;
  const BandDiagonals& k = *stiffness_diagonals_;
  for (Index i = 0; i < n; ++i) {
    double sum = (cm * m.at(0, i) + ck * k.at(0, i)) * x[i];
    for (Index d = 1; d <= std::min(b, i); ++d)
      sum += (cm * m.at(d, i) + ck * k.at(d, i)) * x[i - d];
    for (Index d = 1; d <= std::min(b, n - 1 - i); ++d)
      sum += (cm * m.at(d, i + d) + ck * k.at(d, i + d)) * x[i + d];
    y[i] = sum;
  }
}

template <bool Overwrite>
void BandBridgeSolver::band_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                   VectorRef r) const {
  if (mass_diagonals_->b() == 3)
    subtract_band_forces<3, Overwrite>(*mass_diagonals_, *stiffness_diagonals_, alpha_, beta_,
                                       u.data(), v.data(), a.data(), r.data());
  else
    subtract_band_forces<0, Overwrite>(*mass_diagonals_, *stiffness_diagonals_, alpha_, beta_,
                                       u.data(), v.data(), a.data(), r.data());
}

void BandBridgeSolver::negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                      VectorRef r) const {
  band_forces<true>(u, v, a, r);
}

void BandBridgeSolver::subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                       VectorRef r) const {
  band_forces<false>(u, v, a, r);
}

void BandBridgeSolver::refactorize(const EffectiveCoefficients& c) {
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
  factor_ = &factor_bands_[active_factor()];
  Band& factor = *factor_;
  const Index n = n_dofs(), b = factor.b();
  for (Index j = 0; j < n; ++j)
    for (Index d = 0; d <= b; ++d)
      factor.at(d, j) =
          d <= j ? cm * mass_diagonals_->at(d, j) + ck * stiffness_diagonals_->at(d, j) : 0.0;
  try {
    band_ldlt_in_place(factor);
  } catch (const NumericalError& e) {
    // cm M + ck K is positive definite in exact arithmetic; a failed pivot means round-off:
    // K's entries grow as EJ/a³ and M's shrink as μa, so on elements short enough their ratio
    // (≈ EJ Δt²/(μ a⁴) for Newmark) passes 1/ε (docs/theory.md §4.7).
    throw NumericalError(std::string(e.what()) +
                         ": the effective matrix cm M + ck K is indefinite to round-off; the "
                         "elements are too short for this dt in double precision (use fewer "
                         "elements or a larger dt)");
  }
}

void BandBridgeSolver::solve(const double* const* rhs, double* const* solution, int n_rhs) {
  band_ldlt_solve(*factor_, rhs, solution, n_rhs);
}

void BandBridgeSolver::solve(const double* rhs, double* solution, int n_rhs) {
  band_ldlt_solve(*factor_, rhs, solution, n_rhs);
}

}  // namespace vbi
