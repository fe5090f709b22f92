#include "vbi/linalg/thick_restart_lanczos.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "vbi/core/random.hpp"

namespace vbi {
namespace {

/// Rows a block of the fused passes: 1 024 rows of a 21-vector basis are 172 kB, which stay in
/// the L2 cache between the two products that read them.
constexpr Index row_block = 1024;

/// Orthogonalises w against the first c columns of v by two classical Gram–Schmidt rounds and
/// returns ‖w‖ afterwards; h (length ≥ c) receives the total projection vᵢᵀ w_in, i < c. Three
/// passes over the basis: h₁ = Vᵀ w; then, block by block, w −= V h₁ and h₂ += Vᵀ w (the block
/// still in cache); then w −= V h₂ with ‖w‖² accumulated.
double orthogonalise(const Matrix& v, Index c, Vector& w, Vector& h, Vector& h2) {
  const Index n = v.rows();
  h.head(c).noalias() = v.leftCols(c).transpose() * w;
  h2.head(c).setZero();
  for (Index r0 = 0; r0 < n; r0 += row_block) {
    const Index rows = std::min(row_block, n - r0);
    const auto block = v.block(r0, 0, rows, c);
    auto segment = w.segment(r0, rows);
    segment.noalias() -= block * h.head(c);
    h2.head(c).noalias() += block.transpose() * segment;
  }
  double squared_norm = 0.0;
  for (Index r0 = 0; r0 < n; r0 += row_block) {
    const Index rows = std::min(row_block, n - r0);
    auto segment = w.segment(r0, rows);
    segment.noalias() -= v.block(r0, 0, rows, c) * h2.head(c);
    squared_norm += segment.squaredNorm();
  }
  h.head(c) += h2.head(c);
  return std::sqrt(squared_norm);
}

/// Column c of v: a pseudo-random unit vector orthogonal to the columns before it (the start
/// vector, and the continuation after an invariant subspace). The generator is seeded per
/// column and mapped to [−1, 1) by core/random's uniform01 (specified to the bit, unlike
/// std::uniform_real_distribution), so a run gives the same bits with any standard library.
void random_orthonormal_column(Matrix& v, Index c, Vector& w, Vector& h, Vector& h2) {
  std::mt19937_64 generator(stream_seed(20261217u, static_cast<std::uint64_t>(c), "lanczos"));
  for (Index i = 0; i < w.size(); ++i) w[i] = 2.0 * uniform01(generator) - 1.0;
  double norm = w.norm();
  if (c > 0) norm = orthogonalise(v, c, w, h, h2);
  v.col(c) = w / norm;
}

/// v.leftCols(k) = v · y (y: m × k), row block by row block through a small buffer, so the
/// restart needs no second n × k matrix.
void rotate_basis(Matrix& v, const Matrix& y) {
  const Index n = v.rows(), m = y.rows(), k = y.cols();
  Matrix buffer(row_block, k);
  for (Index r0 = 0; r0 < n; r0 += row_block) {
    const Index rows = std::min(row_block, n - r0);
    buffer.topRows(rows).noalias() = v.block(r0, 0, rows, m) * y;
    v.block(r0, 0, rows, k) = buffer.topRows(rows);
  }
}

}  // namespace

LanczosEigenpairs largest_eigenpairs(Index n, const SymmetricOperator& a,
                                     const LanczosOptions& options) {
  const Index m = options.basis_size;
  const int count = options.count;
  if (count < 1 || count >= m)
    throw std::invalid_argument("Lanczos: count " + std::to_string(count) +
                                " outside [1, basis size " + std::to_string(m) + ")");
  if (m > n)
    throw std::invalid_argument("Lanczos: basis size " + std::to_string(m) + " exceeds order " +
                                std::to_string(n));
  // Thick restart keeps the wanted pairs and about half the others (Wu and Simon's choice):
  // every restart then adds m − kept new directions to a subspace that already holds the best
  // approximations.
  const Index kept = std::min<Index>(m - 1, count + (m - count) / 2);

  Matrix v(n, m);                 // the orthonormal basis
  Matrix t = Matrix::Zero(m, m);  // Vᵀ A V, filled column by column from the projections
  Vector w(n), h(m), h2(m);
  LanczosEigenpairs result;
  random_orthonormal_column(v, 0, w, h, h2);

  Index first = 0;  // columns before `first` are Ritz vectors kept by the last restart
  for (int restart = 0;; ++restart) {
    double beta = 0.0;  // ‖f‖ of the residual after the last column
    for (Index j = first; j < m; ++j) {
      a(v.col(j).data(), w.data());
      ++result.n_operations;
      beta = orthogonalise(v, j + 1, w, h, h2);
      // ‖A v_j‖² = ‖h‖² + ‖f‖² (V orthonormal): no pass over w for it.
      const double norm_aw = std::sqrt(h.head(j + 1).squaredNorm() + beta * beta);
      t.col(j).head(j + 1) = h.head(j + 1);
      t.row(j).head(j + 1) = h.head(j + 1).transpose();
      if (j + 1 == m) break;
      // An invariant subspace (‖f‖ at round-off): go on in a new direction orthogonal to it.
      if (beta <= 1e-13 * norm_aw)
        random_orthonormal_column(v, j + 1, w, h, h2);
      else
        v.col(j + 1) = w / beta;
    }

    const Eigen::SelfAdjointEigenSolver<Matrix> ritz(t);
    if (ritz.info() != Eigen::Success) return result;
    const Vector& theta = ritz.eigenvalues();
    std::vector<Index> order(static_cast<std::size_t>(m));
    std::iota(order.begin(), order.end(), Index{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](Index p, Index q) { return std::abs(theta[p]) > std::abs(theta[q]); });
    // ‖A y − θ y‖ = ‖f‖ |e_mᵀ s| for the Ritz vector y = V s (A V = V T + f e_mᵀ).
    bool converged = true;
    for (int i = 0; i < count && converged; ++i) {
      const Index p = order[static_cast<std::size_t>(i)];
      converged = beta * std::abs(ritz.eigenvectors()(m - 1, p)) <=
                  options.tolerance * std::max(std::abs(theta[p]), 1e-300);
    }
    if (converged) {
      Matrix selected(m, count);
      result.values.resize(count);
      for (int i = 0; i < count; ++i) {
        const Index p = order[static_cast<std::size_t>(i)];
        selected.col(i) = ritz.eigenvectors().col(p);
        result.values[i] = theta[p];
      }
      // The Ritz vectors overwrite the first columns of the basis, which then shrinks in place
      // (a column-major conservativeResize is a realloc): no second n × count matrix beside the
      // basis at the modal analysis's peak.
      rotate_basis(v, selected);
      v.conservativeResize(n, count);
      result.vectors = std::move(v);
      result.converged = true;
      result.n_restarts = restart;
      return result;
    }
    if (restart == options.max_restarts) {
      result.n_restarts = restart;
      return result;
    }

    Matrix selected(m, kept);
    for (Index i = 0; i < kept; ++i)
      selected.col(i) = ritz.eigenvectors().col(order[static_cast<std::size_t>(i)]);
    rotate_basis(v, selected);
    t.setZero();
    for (Index i = 0; i < kept; ++i) t(i, i) = theta[order[static_cast<std::size_t>(i)]];
    // The residual continues the basis; its couplings to the kept vectors, ‖f‖ s_{m,i}, come out
    // of the next column's projections.
    if (beta <= 1e-13 * std::abs(theta[order[0]]))
      random_orthonormal_column(v, kept, w, h, h2);
    else
      v.col(kept) = w / beta;
    first = kept;
  }
}

}  // namespace vbi
