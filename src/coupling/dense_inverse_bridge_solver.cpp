#include "vbi/coupling/dense_inverse_bridge_solver.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

namespace {

BridgeSolver& checked(const std::unique_ptr<BridgeSolver>& factor) {
  if (!factor)
    throw PreconditionError("DenseInverseBridgeSolver", "null", "needs a solver to wrap");
  return *factor;
}

}  // namespace

DenseInverseBridgeSolver::DenseInverseBridgeSolver(std::unique_ptr<BridgeSolver> factor)
    : BridgeSolver(checked(factor).n_dofs(), checked(factor).solves_in_place(),
                   checked(factor).band()),
      factor_(std::move(factor)) {}

void DenseInverseBridgeSolver::refactorize(const EffectiveCoefficients& c) {
  // This solver is the wrapped one's only caller: its factor holds the last coefficients too,
  // and refactorises now.
  factor_->factorize(c);
  const Index n = n_dofs();
  inverse_ = Matrix::Identity(n, n);
  if (factor_->solves_in_place()) {
    factor_->solve(inverse_.data(), inverse_.data(), static_cast<int>(n));
  } else {
    const Matrix columns = inverse_;
    factor_->solve(columns.data(), inverse_.data(), static_cast<int>(n));
  }
  set_dense_inverse(&inverse_);
}

}  // namespace vbi
