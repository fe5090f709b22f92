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
  Matrix& inverse = inverses_[active_factor()];
  inverse = Matrix::Identity(n, n);
  if (factor_->solves_in_place()) {
    factor_->solve(inverse.data(), inverse.data(), static_cast<int>(n));
  } else {
    const Matrix columns = inverse;
    factor_->solve(columns.data(), inverse.data(), static_cast<int>(n));
  }
  set_dense_inverse(&inverse);
}

void DenseInverseBridgeSolver::add_second_factor() {
  factor_->keep_factorizations(2);
  inverses_[1] = Matrix::Zero(n_dofs(), n_dofs());
}

void DenseInverseBridgeSolver::factor_switched(const EffectiveCoefficients& c) {
  // The wrapped solver keeps the same two coefficient sets (each of this solver's
  // factorisations was one of its own): a switch there too, no refactorisation.
  factor_->factorize(c);
  set_dense_inverse(&inverses_[active_factor()]);
}

}  // namespace vbi
