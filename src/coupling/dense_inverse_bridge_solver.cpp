#include "vbi/coupling/dense_inverse_bridge_solver.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

DenseInverseBridgeSolver::DenseInverseBridgeSolver(std::unique_ptr<BridgeSolver> factor)
    : BridgeSolver(factor ? factor->n_dofs() : 0), factor_(std::move(factor)) {
  if (!factor_)
    throw PreconditionError("DenseInverseBridgeSolver", "null", "needs a solver to wrap");
}

void DenseInverseBridgeSolver::factorize(const EffectiveCoefficients& c) {
  factor_->factorize(c);
  if (factor_->n_factorizations() == inverse_of_) return;  // c unchanged: A⁻¹ is current
  const Index n = n_dofs();
  inverse_ = Matrix::Identity(n, n);
  if (factor_->solves_in_place()) {
    factor_->solve(inverse_.data(), inverse_.data(), static_cast<int>(n));
  } else {
    const Matrix columns = inverse_;
    factor_->solve(columns.data(), inverse_.data(), static_cast<int>(n));
  }
  inverse_of_ = factor_->n_factorizations();
}

}  // namespace vbi
