#include "vbi/coupling/bridge_operator.hpp"

#include <algorithm>
#include <string>

#include "../linalg/double_pair.hpp"
#include "band_force_rows.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

/// Values of `m`'s upper triangle on the (superset) upper-triangular pattern `pattern`.
Vector values_on(const SparseMatrix& pattern, const SparseMatrix& m) {
  // m + 0·pattern has exactly pattern's structure (Eigen keeps explicit zeros in sums).
  SparseMatrix aligned = SparseMatrix(m.triangularView<Eigen::Upper>()) + 0.0 * pattern;
  aligned.makeCompressed();
  return Eigen::Map<const Vector>(aligned.valuePtr(), aligned.nonZeros());
}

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

BridgeOperator::BridgeOperator(const Bridge& bridge, Storage storage, SweepKernel kernel)
    : n_(bridge.n_dofs()),
      alpha_(bridge.rayleigh().alpha),
      beta_(bridge.rayleigh().beta),
      sweep_kernel_(kernel == SweepKernel::automatic ? widest_sweep_kernel() : kernel) {
  if (!runs_sweep_kernel(kernel))
    throw PreconditionError("BridgeOperator", kernel == SweepKernel::avx512 ? "avx512" : "avx2",
                            "this processor does not run that build of the sweep");
  // The beam's own bands (BeamStructure): M and K share its half-bandwidth.
  const Index b = bridge.beam().mass_band().b();
  banded_ = storage == Storage::automatic && b <= max_band_bandwidth;
  if (banded_) {
    beam_ = bridge.shared_beam();
    mass_diagonals_ = &beam_->mass_band();
    stiffness_diagonals_ = &beam_->stiffness_band();
    factor_band_ = Band(n_, b);
    return;
  }
  const SparseMatrix mass = bridge.mass(), stiffness = bridge.stiffness();
  pattern_ = SparseMatrix(mass + stiffness).triangularView<Eigen::Upper>();
  pattern_.makeCompressed();
  mass_ = values_on(pattern_, mass);
  stiffness_ = values_on(pattern_, stiffness);
  factor_.analyze(pattern_);
}

// The general path's products below read the upper triangle once and apply each off-diagonal
// entry twice, (i, j) and (j, i). They add the terms into y[i] (or r[i]) in the same order as a
// pass over the full symmetric matrix, column by column, would — ascending j — so the results are
// bit-for-bit those of full storage (M and K are assembled exactly symmetric): in column j, the
// entries above the diagonal feed y[j] (rows i < j, ascending) before the diagonal, and the same
// entries feed y[i] at the position of column j in i's sequence.

void BridgeOperator::apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const {
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
  if (banded_) {
    // y = cm M x + ck K x, row by row: the terms below the diagonal first, then those above.
    const Index n = n_, b = mass_diagonals_->b();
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
    return;
  }
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  y.setZero();
  for (Index j = 0; j < n_dofs(); ++j) {
    const double mx = cm * x[j], kx = ck * x[j];
    double yj = y[j];
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const Index i = inner[k];
      if (i == j) {
        yj += mass_[k] * mx + stiffness_[k] * kx;
      } else {
        y[i] += mass_[k] * mx + stiffness_[k] * kx;
        yj += mass_[k] * (cm * x[i]) + stiffness_[k] * (ck * x[i]);
      }
    }
    y[j] = yj;
  }
}

template <bool Overwrite>
void BridgeOperator::band_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                 VectorRef r) const {
  if (mass_diagonals_->b() == 3)
    subtract_band_forces<3, Overwrite>(*mass_diagonals_, *stiffness_diagonals_, alpha_, beta_,
                                       u.data(), v.data(), a.data(), r.data());
  else
    subtract_band_forces<0, Overwrite>(*mass_diagonals_, *stiffness_diagonals_, alpha_, beta_,
                                       u.data(), v.data(), a.data(), r.data());
}

void BridgeOperator::negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                    VectorRef r) const {
  if (banded_) {
    band_forces<true>(u, v, a, r);
    return;
  }
  r.setZero();
  subtract_forces(u, v, a, r);
}

void BridgeOperator::subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                     VectorRef r) const {
  if (banded_) {
    band_forces<false>(u, v, a, r);
    return;
  }
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  for (Index j = 0; j < n_dofs(); ++j) {
    const double inertial = a[j] + alpha_ * v[j], elastic = u[j] + beta_ * v[j];
    double rj = r[j];
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const Index i = inner[k];
      if (i == j) {
        rj -= mass_[k] * inertial + stiffness_[k] * elastic;
      } else {
        r[i] -= mass_[k] * inertial + stiffness_[k] * elastic;
        rj -= mass_[k] * (a[i] + alpha_ * v[i]) + stiffness_[k] * (u[i] + beta_ * v[i]);
      }
    }
    r[j] = rj;
  }
}

void BridgeOperator::factorize(const EffectiveCoefficients& c) {
  if (c == factorized_for_) return;
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
  factorized_for_ = {-1.0, -1.0, -1.0};  // until the factorisation below has succeeded
  if (banded_) {
    const Index b = factor_band_.b();
    for (Index j = 0; j < n_; ++j)
      for (Index d = 0; d <= b; ++d)
        factor_band_.at(d, j) =
            d <= j ? cm * mass_diagonals_->at(d, j) + ck * stiffness_diagonals_->at(d, j) : 0.0;
    try {
      band_ldlt_in_place(factor_band_);
    } catch (const NumericalError& e) {
      // cm M + ck K is positive definite in exact arithmetic; a failed pivot means round-off:
      // K's entries grow as EJ/a³ and M's shrink as μa, so on elements short enough their ratio
      // (≈ EJ Δt²/(μ a⁴) for Newmark) passes 1/ε (docs/theory.md §4.7).
      throw NumericalError(std::string(e.what()) +
                           ": the effective matrix cm M + ck K is indefinite to round-off; the "
                           "elements are too short for this dt in double precision (use fewer "
                           "elements or a larger dt)");
    }
  } else {
    Eigen::Map<Vector>(pattern_.valuePtr(), pattern_.nonZeros()) = cm * mass_ + ck * stiffness_;
    factor_.factorize(pattern_);
  }
  factorized_for_ = c;
  ++n_factorizations_;
  if (n_ <= dense_inverse_limit) {
    inverse_ = Matrix::Identity(n_, n_);
    if (banded_) {
      solve(inverse_.data(), inverse_.data(), static_cast<int>(n_));  // in place
    } else {
      const Matrix columns = inverse_;
      solve(columns.data(), inverse_.data(), static_cast<int>(n_));
    }
  }
}

void BridgeOperator::solve(const double* const* rhs, double* const* solution, int n_rhs) {
  if (banded_) {
    band_ldlt_solve(factor_band_, rhs, solution, n_rhs);
    return;
  }
  for (int c = 0; c < n_rhs; ++c) factor_.solve(rhs[c], solution[c], 1);
}

void BridgeOperator::solve(const double* rhs, double* solution, int n_rhs) {
  if (banded_) {
    band_ldlt_solve(factor_band_, rhs, solution, n_rhs);
    return;
  }
  factor_.solve(rhs, solution, n_rhs);
}

}  // namespace vbi
