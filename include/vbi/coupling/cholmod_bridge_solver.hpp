#pragma once
/// \file
/// The general implementation of BridgeSolver (bridge_solver.hpp): the upper triangles of M and K
/// on one shared sparsity pattern and CHOLMOD's factor of the effective matrix (supernodal where
/// CHOLMOD finds it pays). Only the upper triangles are stored (CHOLMOD reads no more): half the
/// memory and half the memory traffic of the products of full symmetric storage. For any pattern;
/// on a beam, the reference the band path is tested and measured against.

#include "vbi/coupling/bridge_solver.hpp"
#include "vbi/linalg/cholmod_factor.hpp"

namespace vbi {

class CholmodBridgeSolver final : public BridgeSolver {
 public:
  explicit CholmodBridgeSolver(const Bridge& bridge);

  void apply(const EffectiveCoefficients& c, ConstVectorRef x, VectorRef y) const override;
  void subtract_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                       VectorRef r) const override;
  void negated_forces(ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                      VectorRef r) const override;
  void solve(const double* rhs, double* solution, int n_rhs) override;
  void solve(const double* const* rhs, double* const* solution, int n_rhs) override;

 private:
  void refactorize(const EffectiveCoefficients& c) override;
  void add_second_factor() override;
  CholmodFactor& factor() { return factors_[active_factor()]; }

  double alpha_, beta_;      ///< Rayleigh coefficients [1/s], [s]
  SparseMatrix pattern_;     ///< upper triangle of the effective matrix; values: factorize()
  Vector mass_, stiffness_;  ///< upper-triangle values on pattern_'s nonzeros
  CholmodFactor factors_[2];  ///< the first, and a second where two are kept (one pattern)
};

}  // namespace vbi
