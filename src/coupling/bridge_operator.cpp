#include "vbi/coupling/bridge_operator.hpp"

namespace vbi {
namespace {

/// Values of `m` on the (superset) pattern `pattern`.
Vector values_on(const SparseMatrix& pattern, const SparseMatrix& m) {
  // m + 0·pattern has exactly pattern's structure (Eigen keeps explicit zeros in sums).
  SparseMatrix aligned = m + 0.0 * pattern;
  aligned.makeCompressed();
  return Eigen::Map<const Vector>(aligned.valuePtr(), aligned.nonZeros());
}

}  // namespace

BridgeOperator::BridgeOperator(const Bridge& bridge) {
  pattern_ = bridge.mass() + bridge.damping() + bridge.stiffness();
  pattern_.makeCompressed();
  mass_ = values_on(pattern_, bridge.mass());
  damping_ = values_on(pattern_, bridge.damping());
  stiffness_ = values_on(pattern_, bridge.stiffness());
  factor_.analyze(pattern_);
}

void BridgeOperator::apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const {
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  y.setZero();
  for (Index j = 0; j < n_dofs(); ++j) {
    const double xj = x[j];
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      y[inner[k]] += (c.mass * mass_[k] + c.damping * damping_[k] + c.stiffness * stiffness_[k]) * xj;
  }
}

void BridgeOperator::subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                     VectorRef r) const {
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  for (Index j = 0; j < n_dofs(); ++j) {
    const double uj = u[j], vj = v[j], aj = a[j];
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      r[inner[k]] -= mass_[k] * aj + damping_[k] * vj + stiffness_[k] * uj;
  }
}

void BridgeOperator::factorize(const EffectiveCoefficients& c) {
  if (c == factorized_for_ && factor_.is_factorized()) return;
  Eigen::Map<Vector>(pattern_.valuePtr(), pattern_.nonZeros()) =
      c.mass * mass_ + c.damping * damping_ + c.stiffness * stiffness_;
  factorized_for_ = c;
  factor_.factorize(pattern_);
}

}  // namespace vbi
