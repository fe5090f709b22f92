#pragma once
/// \file
/// A small bridge's BridgeSolver (bridge_solver.hpp) that keeps A⁻¹ densely beside another
/// solver's factor (n solves per factorisation): a point load's response A⁻¹ N(x) is then four of
/// its columns, and the Schur block of the coupled solve four entries of it a wheel pair, not a
/// solve (the seed bridges, ~40 DOFs). Products, factor and solves are the wrapped solver's, so
/// every result but A⁻¹ itself is bit for bit the wrapped solver's.

#include "vbi/coupling/bridge_solver.hpp"

namespace vbi {

class DenseInverseBridgeSolver final : public BridgeSolver {
 public:
  /// `factor`: the solver whose factor the inverse is formed from (not null).
  explicit DenseInverseBridgeSolver(std::unique_ptr<BridgeSolver> factor);

  void apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const override {
    factor_->apply(c, x, y);
  }
  void subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                       VectorRef r) const override {
    factor_->subtract_forces(u, v, a, r);
  }
  void negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                      VectorRef r) const override {
    factor_->negated_forces(u, v, a, r);
  }
  void solve(const double* rhs, double* solution, int n_rhs) override {
    factor_->solve(rhs, solution, n_rhs);
  }
  void solve(const double* const* rhs, double* const* solution, int n_rhs) override {
    factor_->solve(rhs, solution, n_rhs);
  }
  bool keeps_dense_inverse() const override { return true; }

 private:
  /// The wrapped factorisation, then A⁻¹ from n solves.
  void refactorize(const EffectiveCoefficients& c) override;
  /// The wrapped solver keeps two factors too, and a second A⁻¹ is sized.
  void add_second_factor() override;
  /// The wrapped solver switches to the factor of c, and dense_inverse() to its A⁻¹.
  void factor_switched(const EffectiveCoefficients& c) override;

  std::unique_ptr<BridgeSolver> factor_;
  Matrix inverses_[2];  ///< A⁻¹ of each kept factor, after its first factorize()
};

}  // namespace vbi
