#include "vbi/structure/modal_analysis.hpp"

#include <Spectra/MatOp/SparseCholesky.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/linalg/cholmod_factor.hpp"

namespace vbi {
namespace {

/// Spectra's shift-invert operator y = (K − σM)⁻¹ x, through CHOLMOD. Only σ = 0 is used (K is
/// positive definite for a beam pinned at its supports), so K is factorised once.
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const SparseMatrix& stiffness, const SparseMatrix& mass)
      : stiffness_(stiffness), mass_(mass) {}
  Index rows() const { return stiffness_.rows(); }
  Index cols() const { return stiffness_.cols(); }
  void set_shift(const Scalar& sigma) {
    SparseMatrix shifted = stiffness_ - sigma * mass_;
    shifted.makeCompressed();
    factor_.factorize(shifted);
  }
  void perform_op(const Scalar* x_in, Scalar* y_out) const { factor_.solve(x_in, y_out, 1); }

 private:
  const SparseMatrix& stiffness_;
  const SparseMatrix& mass_;
  mutable CholmodFactor factor_;  // solve() reuses CHOLMOD workspace; Spectra calls it as const
};

std::vector<double> dense_frequencies(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                      int count) {
  const Matrix k = Matrix(stiffness), m = Matrix(mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(k, m, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) throw NumericalError("dense eigen-solver failed");
  std::vector<double> omega(count);
  for (int i = 0; i < count; ++i) omega[i] = std::sqrt(std::max(0.0, solver.eigenvalues()[i]));
  return omega;
}

}  // namespace

std::vector<double> lowest_circular_frequencies(const SparseMatrix& stiffness,
                                                const SparseMatrix& mass, int count) {
  const Index n = stiffness.rows();
  if (count < 1 || count > n)
    throw std::invalid_argument("mode count " + std::to_string(count) + " outside [1, " +
                                std::to_string(n) + "]");
  if (n <= 400) return dense_frequencies(stiffness, mass, count);

  CholmodShiftInvert op(stiffness, mass);
  Spectra::SparseSymMatProd<double> mass_op(mass);
  const Index ncv = std::min<Index>(n, std::max<Index>(2 * count + 1, 20));
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigs(op, mass_op, count, ncv, 0.0);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw NumericalError("Lanczos eigen-solver did not converge for " + std::to_string(count) +
                         " modes of " + std::to_string(n) + " DOFs");
  const Vector lambda = eigs.eigenvalues();
  std::vector<double> omega(count);
  for (int i = 0; i < count; ++i) {
    // A 1-D fourth-order operator has cond(K) ~ (span/element)^4: past ~10^4 elements per span
    // it exceeds 1/eps and the lowest eigenvalues are lost to round-off. Say so, don't print 0.
    if (!(lambda[i] > 0.0) || !std::isfinite(lambda[i]))
      throw NumericalError("eigenvalue " + std::to_string(i + 1) +
                           " lost to round-off: the mesh is too fine for double precision "
                           "(use fewer elements per span)");
    omega[i] = std::sqrt(lambda[i]);
  }
  std::sort(omega.begin(), omega.end());
  return omega;
}

double highest_circular_frequency(const SparseMatrix& stiffness, const SparseMatrix& mass) {
  const Index n = stiffness.rows();
  if (n <= 400) {
    const Matrix k = Matrix(stiffness), m = Matrix(mass);
    Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(k, m, Eigen::EigenvaluesOnly);
    return std::sqrt(solver.eigenvalues()[n - 1]);
  }
  Spectra::SparseSymMatProd<double> k_op(stiffness);
  Spectra::SparseCholesky<double> m_op(mass);
  Spectra::SymGEigsSolver<Spectra::SparseSymMatProd<double>, Spectra::SparseCholesky<double>,
                          Spectra::GEigsMode::Cholesky>
      eigs(k_op, m_op, 1, std::min<Index>(n, 20));
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-6);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw NumericalError("Lanczos did not converge for the highest frequency");
  return std::sqrt(eigs.eigenvalues()[0]);
}

std::vector<double> lowest_frequencies_hz(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                          int count) {
  std::vector<double> f = lowest_circular_frequencies(stiffness, mass, count);
  for (double& x : f) x /= 2.0 * M_PI;
  return f;
}

}  // namespace vbi
