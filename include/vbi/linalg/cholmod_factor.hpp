#pragma once
/// \file
/// RAII wrapper of a CHOLMOD sparse Cholesky factorisation of a symmetric positive definite matrix.
///
/// The pattern is analysed once (`analyze`: fill-reducing ordering, symbolic factor); numeric
/// factorisations with the same pattern reuse it (`factorize`). Solves go through cholmod_solve2
/// with workspaces kept between calls, so a time loop that solves with the same number of
/// right-hand sides allocates nothing after its first solve.
///
/// Each CholmodFactor owns its own cholmod_common (CHOLMOD keeps scratch space there), so two
/// threads must never use the same object; give each thread its own.

#include <memory>

#include "vbi/linalg/sparse.hpp"

namespace vbi {

class CholmodFactor {
 public:
  CholmodFactor();
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  /// Symbolic analysis of the pattern of `matrix` (only its upper triangle is read). Must precede
  /// `factorize`; later matrices must have the same pattern (or a subset of it).
  void analyze(const SparseMatrix& matrix);

  /// Numeric factorisation of `matrix` (upper triangle read). Throws NumericalError naming the
  /// failing column if the matrix is not positive definite.
  void factorize(const SparseMatrix& matrix);

  /// Solves A X = B for `n_rhs` column-major right-hand sides of length n() each.
  /// `rhs` and `solution` may not alias. Allocation-free after the first call with this n_rhs.
  void solve(const double* rhs, double* solution, int n_rhs = 1);
  void solve(const Vector& rhs, Vector& solution) {
    solution.resize(rhs.size());
    solve(rhs.data(), solution.data(), 1);
  }

  Index n() const { return n_; }
  bool is_factorized() const { return factorized_; }
  long n_numeric_factorizations() const { return n_numeric_factorizations_; }
  long n_symbolic_analyses() const { return n_symbolic_analyses_; }
  long n_solves() const { return n_solves_; }

 private:
  // The CHOLMOD handles (cholmod_common, the factor, cholmod_solve2's workspaces) live in Impl,
  // defined in src/linalg/cholmod_factor.cpp, so that no CHOLMOD type or header is part of the
  // public API.
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Index n_ = 0;
  bool factorized_ = false;
  long n_numeric_factorizations_ = 0;
  long n_symbolic_analyses_ = 0;
  long n_solves_ = 0;
};

}  // namespace vbi
