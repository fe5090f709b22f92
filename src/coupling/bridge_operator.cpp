#include "vbi/coupling/bridge_operator.hpp"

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

BridgeOperator::BridgeOperator(const Bridge& bridge)
    : alpha_(bridge.rayleigh().alpha), beta_(bridge.rayleigh().beta) {
  pattern_ = SparseMatrix(bridge.mass() + bridge.stiffness()).triangularView<Eigen::Upper>();
  pattern_.makeCompressed();
  mass_ = values_on(pattern_, bridge.mass());
  stiffness_ = values_on(pattern_, bridge.stiffness());
  factor_.analyze(pattern_);
}

// The products below read the upper triangle once and apply each off-diagonal entry twice,
// (i, j) and (j, i). They add the terms into y[i] (or r[i]) in the same order as a pass over
// the full symmetric matrix, column by column, would — ascending j — so the results are
// bit-for-bit those of full storage (M and K are assembled exactly symmetric): in column j, the
// entries above the diagonal feed y[j] (rows i < j, ascending) before the diagonal, and the same
// entries feed y[i] at the position of column j in i's sequence.

void BridgeOperator::apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const {
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  const double cm = c.mass + c.damping * alpha_, ck = c.stiffness + c.damping * beta_;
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

void BridgeOperator::subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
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

void BridgeOperator::factorize(const EffectiveCoefficients& c) {
  if (c == factorized_for_ && factor_.is_factorized()) return;
  Eigen::Map<Vector>(pattern_.valuePtr(), pattern_.nonZeros()) =
      (c.mass + c.damping * alpha_) * mass_ + (c.stiffness + c.damping * beta_) * stiffness_;
  factorized_for_ = c;
  factor_.factorize(pattern_);
  if (n_dofs() <= dense_inverse_limit) {
    inverse_ = Matrix::Identity(n_dofs(), n_dofs());
    Matrix columns = inverse_;
    factor_.solve(columns.data(), inverse_.data(), static_cast<int>(n_dofs()));
  }
}

void BridgeOperator::solve(const double* rhs, double* solution, int n_rhs) {
  if (inverse_.size() == 0) {
    factor_.solve(rhs, solution, n_rhs);
    return;
  }
  const Index n = n_dofs();
  Eigen::Map<const Matrix> b(rhs, n, n_rhs);
  Eigen::Map<Matrix> x(solution, n, n_rhs);
  // Column by column: matrix-vector products never allocate (a matrix-matrix product may).
  for (int j = 0; j < n_rhs; ++j) x.col(j).noalias() = inverse_ * b.col(j);
}

}  // namespace vbi
