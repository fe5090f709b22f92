#include "vbi/coupling/cholmod_bridge_solver.hpp"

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

}  // namespace

CholmodBridgeSolver::CholmodBridgeSolver(const Bridge& bridge)
    // Not in place: CHOLMOD solves a column-major block at once and reads its input while it
    // writes.
    : BridgeSolver(bridge.n_dofs(), false, nullptr),
      alpha_(bridge.rayleigh().alpha),
      beta_(bridge.rayleigh().beta) {
  const SparseMatrix mass = bridge.mass(), stiffness = bridge.stiffness();
  pattern_ = SparseMatrix(mass + stiffness).triangularView<Eigen::Upper>();
  pattern_.makeCompressed();
  mass_ = values_on(pattern_, mass);
  stiffness_ = values_on(pattern_, stiffness);
  factors_[0].analyze(pattern_);
}

void CholmodBridgeSolver::add_second_factor() { factors_[1].analyze(pattern_); }

// The products below read the upper triangle once and apply each off-diagonal
// entry twice, (i, j) and (j, i). They add the terms into y[i] (or r[i]) in the same order as a
// pass over the full symmetric matrix, column by column, would — ascending j — so the results are
// bit-for-bit those of full storage (M and K are assembled exactly symmetric): in column j, the
// entries above the diagonal feed y[j] (rows i < j, ascending) before the diagonal, and the same
// entries feed y[i] at the position of column j in i's sequence.

void CholmodBridgeSolver::apply(const EffectiveCoefficients& c, ConstVectorRef x,
                                VectorRef y) const {
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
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

void CholmodBridgeSolver::negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                         VectorRef r) const {
  r.setZero();
  subtract_forces(u, v, a, r);
}

void CholmodBridgeSolver::subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                          VectorRef r) const {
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

void CholmodBridgeSolver::refactorize(const EffectiveCoefficients& c) {
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
  Eigen::Map<Vector>(pattern_.valuePtr(), pattern_.nonZeros()) = cm * mass_ + ck * stiffness_;
  factor().factorize(pattern_);
}

void CholmodBridgeSolver::solve(const double* const* rhs, double* const* solution, int n_rhs) {
  CholmodFactor& active = factor();
  for (int c = 0; c < n_rhs; ++c) active.solve(rhs[c], solution[c], 1);
}

void CholmodBridgeSolver::solve(const double* rhs, double* solution, int n_rhs) {
  factor().solve(rhs, solution, n_rhs);
}

}  // namespace vbi
