// The band path's sweeps of a fused time step (BridgeOperator::forward_sweep, backward_sweep).
//
// Why: at 10⁶ DOFs the solve's recurrences are latency-bound (each row's result feeds the next:
// one product and one difference on the chain a row), while the predictor and the force product
// are bound by their loads and the memory. The forward sweep takes them in its own pass, block by
// block through buffers that stay in L1, so the predicted state and r never go to memory; on AVX2
// processors the next block's predictor and product run in the chains' loop and overlap with
// them. Every pass prefetches in software: it reads more streams than the hardware prefetcher
// follows (docs/theory.md §4.8; benchmarks/README.md, "The fused step").
//
// Every value is computed by the expressions of the separate passes, in their order: the
// predictor of LinearPredictor::predict, the force product of subtract_band_forces<3, true>
// (bridge_operator.cpp), the recurrences of band3_ldlt_solve (linalg/band.cpp). So the results
// are bit for bit the same (tests/coupling/fused_step_test.cpp compares whole histories).

#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>

#include "../linalg/double_pair.hpp"
#include "band_force_rows.hpp"
#include "vbi/core/error.hpp"
#include "vbi/coupling/bridge_operator.hpp"

namespace vbi {
namespace {

constexpr Index b = 3;  // the half-bandwidth of every beam's M, K and factor

/// Row j of the forward recurrence of band3_ldlt_solve for K columns with right-hand sides x,
/// the last three results of each column in `previous` (registers, once inlined); a column's rows
/// below its start are not written (they are +0).
template <int K>
inline void forward_chain_row(const double* factor, Index j, const double (&x)[K],
                              double (&previous1)[K], double (&previous2)[K],
                              double (&previous3)[K], double* const (&y)[K],
                              const Index (&start)[K]) {
  const double* column = factor + j * (b + 1);
  for (int c = 0; c < K; ++c) {
    double sum = x[c];
    if (j >= b) {
      sum -= column[3] * previous3[c];
      sum -= column[2] * previous2[c];
      sum -= column[1] * previous1[c];
    } else {  // the first rows: their terms only, in the order of the general loop
      if (j == 2) sum -= column[2] * previous2[c];
      if (j >= 1) sum -= column[1] * previous1[c];
    }
    previous3[c] = previous2[c];
    previous2[c] = previous1[c];
    previous1[c] = sum;
    if (j >= start[c]) y[c][j] = sum;
  }
}

/// Takes the entries of row j into x: a point column's value, or a load added to column 0 (of a
/// sweep with forces).
struct EntryCursor {
  const BridgeOperator::SweepEntry* entries;
  int n_entries;
  int next = 0;
  Index next_row() const { return next < n_entries ? entries[next].row : -1; }
  /// x: the K right-hand sides of row j (the sweep's entries name columns below K).
  template <bool Forces, int K>
  void take(Index j, double (&x)[K]) {
    for (; next < n_entries && entries[next].row == j; ++next) {
      const auto& e = entries[next];
      if (Forces && e.column == 0)
        x[0] += e.value;
      else if (static_cast<unsigned>(e.column) < static_cast<unsigned>(K))
        x[e.column] = e.value;
    }
  }
};

template <int K>
void forward_point_columns(const Band& factor, const BridgeOperator::SweepEntry* entries,
                           int n_entries, const BridgeOperator::SweepColumn* columns) {
  double* y[K];
  Index start[K];
  Index first = factor.n();
  for (int c = 0; c < K; ++c) {
    y[c] = columns[c].y;
    start[c] = columns[c].start;
    first = std::min(first, columns[c].start);
  }
  // Before the first entry every column is exactly +0: nothing to do (the chain's registers
  // already hold +0).
  double previous1[K] = {}, previous2[K] = {}, previous3[K] = {};
  EntryCursor cursor{entries, n_entries};
  const Index n = factor.n();
  for (Index j = first; j < n; ++j) {
    double x[K] = {};
    if (cursor.next_row() == j) cursor.take<false>(j, x);
    forward_chain_row(factor.data(), j, x, previous1, previous2, previous3, y, start);
  }
}

/// The pointers a sweep with forces works through: each column's storage and start (column 0,
/// the forces', from row 0), and the diagonals of M and K.
template <int K>
void sweep_pointers(const BandDiagonals& m, const BandDiagonals& k,
                    const BridgeOperator::SweepColumn* columns, double* (&y)[K], Index (&start)[K],
                    const double* (&md)[b + 1], const double* (&kd)[b + 1]) {
  for (int c = 0; c < K; ++c) {
    y[c] = columns[c].y;
    start[c] = c == 0 ? 0 : columns[c].start;
  }
  for (Index d = 0; d <= b; ++d) {
    md[d] = m.diagonal(d);
    kd[d] = k.diagonal(d);
  }
}

/// Four doubles in one AVX register (vector extension, as DoublePair): lane by lane the same IEEE
/// products and sums as the scalar code. Used only inside functions compiled for AVX2, and only
/// products and sums: no FMA is enabled there, so nothing is contracted (the same bits).
using DoubleQuad = double __attribute__((vector_size(32)));

/// Whether this processor runs AVX2 (checked once, after the CPU model is initialised: the
/// check may run before the library's own constructors).
bool has_avx2() {
  static const bool yes = (__builtin_cpu_init(), __builtin_cpu_supports("avx2") != 0);
  return yes;
}

__attribute__((target("avx2"))) inline DoubleQuad load_quad(const double* p) {
  DoubleQuad x;
  std::memcpy(&x, p, sizeof x);  // unaligned
  return x;
}

/// Interior rows i .. i + 3 of r = 0 − (M w1 + K w2), the terms in subtract_band_forces' order
/// (bridge_operator.cpp) in each lane.
__attribute__((target("avx2"))) inline void force_quad(const double* const* md,
                                                       const double* const* kd,
                                                       const double* __restrict w1,
                                                       const double* __restrict w2, Index i,
                                                       double* __restrict r) {
  DoubleQuad sum =
      load_quad(md[0] + i) * load_quad(w1 + i) + load_quad(kd[0] + i) * load_quad(w2 + i);
  for (Index d = 1; d <= b; ++d)
    sum += load_quad(md[d] + i - d) * load_quad(w1 + i - d) +
           load_quad(kd[d] + i - d) * load_quad(w2 + i - d) +
           load_quad(md[d] + i) * load_quad(w1 + i + d) +
           load_quad(kd[d] + i) * load_quad(w2 + i + d);
  const DoubleQuad result = DoubleQuad{0.0, 0.0, 0.0, 0.0} - sum;
  std::memcpy(r + i, &result, sizeof result);
}

/// Row i of the force product's inputs w1 = 0 + α ṽ (the residual's acceleration argument is
/// zero) and w2 = ũ + β ṽ, with ũ, ṽ from LinearPredictor::predict.
inline void predict_row(const LinearPredictor& predictor, double alpha, double beta,
                        const double* u, const double* v, const double* a, double* w1, double* w2,
                        Index i) {
  double u_predicted, v_predicted;
  predictor.predict(u[i], v[i], a[i], u_predicted, v_predicted);
  w1[i] = 0.0 + alpha * v_predicted;
  w2[i] = u_predicted + beta * v_predicted;
}

/// Rows i .. i + 3 of w1 = 0 + α ṽ and w2 = ũ + β ṽ, with LinearPredictor::predict's expressions
/// in each lane.
__attribute__((target("avx2"))) inline void predict_quad(
    const LinearPredictor& predictor, double alpha, double beta, const double* __restrict u,
    const double* __restrict v, const double* __restrict a, double* __restrict w1,
    double* __restrict w2, Index i) {
  const DoubleQuad ui = load_quad(u + i), vi = load_quad(v + i), ai = load_quad(a + i);
  const DoubleQuad u_predicted = ui + predictor.h * vi + predictor.c_u * ai;
  const DoubleQuad v_predicted = vi + predictor.c_v * ai;
  const DoubleQuad x1 = DoubleQuad{0.0, 0.0, 0.0, 0.0} + alpha * v_predicted;
  const DoubleQuad x2 = u_predicted + beta * v_predicted;
  std::memcpy(w1 + i, &x1, sizeof x1);
  std::memcpy(w2 + i, &x2, sizeof x2);
}

/// Prefetches the cache lines of [p, p + count) doubles.
inline void prefetch_doubles(const double* p, Index count) {
  for (Index i = 0; i < count; i += 8) __builtin_prefetch(p + i);
}

/// The sweep with forces: column 0's right-hand side is the force product of the predicted state.
///
/// By blocks of rows, in three tight loops a block whose buffers stay in L1: the predictor (w),
/// the force product (r), the chains. The chains are latency-bound (one product and one
/// difference on each column's chain a row) and leave the memory system idle, so they prefetch
/// the next block's M, K, u, v, a and factor: the other two loops then find their data in cache.
/// The predicted state and r never go to memory.
template <int K>
void forward_with_forces(const BandDiagonals& m, const BandDiagonals& k, double alpha, double beta,
                         const LinearPredictor& predictor, const double* __restrict u,
                         const double* __restrict v, const double* __restrict a, const Band& factor,
                         const BridgeOperator::SweepEntry* entries, int n_entries,
                         const BridgeOperator::SweepColumn* columns) {
  constexpr Index block = 256;
  const Index n = m.n();
  const double* const data = factor.data();
  double* y[K];
  Index start[K];
  const double* md[b + 1];
  const double* kd[b + 1];
  sweep_pointers(m, k, columns, y, start, md, kd);
  EntryCursor cursor{entries, n_entries};
  double w1_buffer[block + 2 * b], w2_buffer[block + 2 * b], r_buffer[block];
  // The chains' last three results, in registers: +0 before row 0.
  double previous1[K] = {}, previous2[K] = {}, previous3[K] = {};
  for (Index i0 = 0; i0 < n; i0 += block) {
    const Index i1 = std::min(n, i0 + block);
    const Index first = std::max<Index>(0, i0 - b), last = std::min(n, i1 + b);
    // w1 = 0 + α ṽ (the residual's acceleration argument is zero), w2 = ũ + β ṽ, for the block
    // and b rows each side (recomputed by the next block: the same bits); w[i] lives at
    // buffer[i − i0 + b].
    double* __restrict w1 = w1_buffer + b - i0;
    double* __restrict w2 = w2_buffer + b - i0;
    for (Index i = first; i < last; ++i) predict_row(predictor, alpha, beta, u, v, a, w1, w2, i);
    // r = 0 − (M w1 + K w2), the terms in subtract_band_forces' order; r[i] at r_buffer[i − i0].
    double* __restrict r = r_buffer - i0;
    const auto one_row = [&](Index i) { r[i] = 0.0 - band_force_row(md, kd, w1, w2, i, n, b); };
    const Index interior_begin = std::max(i0, b),
                interior_end = std::max(interior_begin, std::min(i1, n - b));
    for (Index i = i0; i < std::min(i1, interior_begin); ++i) one_row(i);
    Index i = interior_begin;
    for (; i + 2 <= interior_end; i += 2)
      store_pair(r + i, DoublePair{0.0, 0.0} - band_force_pair(md, kd, w1, w2, i, b));
    for (; i < i1; ++i) one_row(i);
    // The chains through the block, prefetching the next block's data beside them.
    const Index next_first = std::min(n, i1 + block), next_last = std::min(n, i1 + 2 * block);
    const Index prefetch_rows = next_last - next_first;
    Index prefetched = 0;  // rows of the next block prefetched so far
    for (Index j = i0; j < i1; ++j) {
      if (prefetched < prefetch_rows && ((j - i0) & 7) == 0) {
        // Eight rows of each stream (one cache line) per eight rows of the chain.
        const Index p = next_first + prefetched;
        const Index count = std::min<Index>(8, prefetch_rows - prefetched);
        for (Index d = 0; d <= b; ++d) {
          __builtin_prefetch(md[d] + p + b);
          __builtin_prefetch(kd[d] + p + b);
        }
        __builtin_prefetch(u + p + b);
        __builtin_prefetch(v + p + b);
        __builtin_prefetch(a + p + b);
        prefetch_doubles(data + (p) * (b + 1), count * (b + 1));
        prefetched += count;
      }
      double x[K] = {};
      x[0] = r[j];
      if (cursor.next_row() == j) cursor.take<true>(j, x);
      forward_chain_row(data, j, x, previous1, previous2, previous3, y, start);
    }
  }
}

/// forward_with_forces for processors with AVX2, software-pipelined: while the chains run
/// through block k, the same loop predicts and forms the force product of block k + 1 (four rows
/// of each a turn, the product four rows at a time), so the chains' latency and the product's
/// loads overlap instead of following each other. The same expressions as forward_with_forces in
/// every lane: the same bits.
template <int K>
__attribute__((target("avx2"))) void forward_with_forces_pipelined(
    const BandDiagonals& m, const BandDiagonals& k, double alpha, double beta,
    const LinearPredictor& predictor, const double* __restrict u, const double* __restrict v,
    const double* __restrict a, const Band& factor, const BridgeOperator::SweepEntry* entries,
    int n_entries, const BridgeOperator::SweepColumn* columns) {
  constexpr Index block = 256;           // a multiple of 4
  constexpr Index prefetch_ahead = 512;  // rows
  const Index n = m.n();
  const double* const data = factor.data();
  double* y[K];
  Index start[K];
  const double* md[b + 1];
  const double* kd[b + 1];
  sweep_pointers(m, k, columns, y, start, md, kd);
  EntryCursor cursor{entries, n_entries};
  // w of the block being formed, rows [base − b, base + block + b): w[i] at buffer[i − base + b].
  double w1_buffer[block + 2 * b], w2_buffer[block + 2 * b];
  double r_buffer[2][block];
  const auto predict_row = [&](double* w1, double* w2, Index i) {
    vbi::predict_row(predictor, alpha, beta, u, v, a, w1, w2, i);
  };
  // Row i of r = 0 − (M w1 + K w2) in subtract_band_forces' order (any row).
  const auto force_row = [&](const double* w1, const double* w2, Index i) {
    return 0.0 - band_force_row(md, kd, w1, w2, i, n, b);
  };

  // Block 0's w and r before the loop.
  {
    double* w1 = w1_buffer + b;
    double* w2 = w2_buffer + b;
    for (Index i = 0; i < std::min(n, block + b); ++i) predict_row(w1, w2, i);
    // Four rows at a time where they are interior (a row at a time costs several times more).
    const Index first_end = std::min(n, block), quad_end = std::min(first_end, n - b);
    Index i = 0;
    for (; i < std::min(b, first_end); ++i) r_buffer[0][i] = force_row(w1, w2, i);
    for (; i + 4 <= quad_end; i += 4) force_quad(md, kd, w1, w2, i, r_buffer[0]);
    for (; i < first_end; ++i) r_buffer[0][i] = force_row(w1, w2, i);
  }
  // The chains' last three results, in registers: +0 before row 0 (two columns: in pairs).
  double previous1[K] = {}, previous2[K] = {}, previous3[K] = {};
  DoublePair pair1 = {0.0, 0.0}, pair2 = {0.0, 0.0}, pair3 = {0.0, 0.0};
  int current = 0;
  for (Index i0 = 0; i0 < n; i0 += block, current ^= 1) {
    const Index i1 = std::min(n, i0 + block), i2 = std::min(n, i1 + block);
    const double* r = r_buffer[current] - i0;
    double* r_next = r_buffer[current ^ 1] - i1;
    // The next block's w, rebased at i1 (block k's product, done, needs its w no more).
    double* w1 = w1_buffer + b - i1;
    double* w2 = w2_buffer + b - i1;
    const Index predict_end = std::min(n, i2 + b), quad_end = std::min(i2, n - b);
    Index predicted = std::max<Index>(0, i1 - b);  // the next row to predict
    Index formed = i1;                             // the next row of the product
    for (Index j = i0; j < i1; j += 4) {
      if ((j & 7) == 0 && j + prefetch_ahead < n) {  // a line of each stream per eight rows
        const Index p = j + prefetch_ahead;
        for (Index d = 0; d <= b; ++d) {
          __builtin_prefetch(md[d] + p);
          __builtin_prefetch(kd[d] + p);
        }
        __builtin_prefetch(u + p);
        __builtin_prefetch(v + p);
        __builtin_prefetch(a + p);
        prefetch_doubles(data + p * (b + 1), 8 * (b + 1));
      }
      if (predicted + 4 <= predict_end) {
        predict_quad(predictor, alpha, beta, u, v, a, w1, w2, predicted);
        predicted += 4;
      } else {
        for (; predicted < predict_end; ++predicted) predict_row(w1, w2, predicted);
      }
      if (formed + 4 <= quad_end && formed + 4 + b <= predicted) {
        force_quad(md, kd, w1, w2, formed, r_next);
        formed += 4;
      }
      for (Index row = j; row < std::min(j + 4, i1); ++row) {
        double x[K] = {};
        x[0] = r[row];
        if (cursor.next_row() == row) cursor.take<true>(row, x);
        const double* column = data + row * (b + 1);
        if constexpr (K == 2) {
          // The two chains in the lanes of one register (a coefficient times each column's
          // result: the scalar products and differences).
          DoublePair sum = {x[0], x[1]};
          const auto coefficient = [&](Index d) { return DoublePair{column[d], column[d]}; };
          if (row >= b) {
            sum -= coefficient(3) * pair3;
            sum -= coefficient(2) * pair2;
            sum -= coefficient(1) * pair1;
          } else {
            if (row == 2) sum -= coefficient(2) * pair2;
            if (row >= 1) sum -= coefficient(1) * pair1;
          }
          pair3 = pair2;
          pair2 = pair1;
          pair1 = sum;
          y[0][row] = sum[0];
          if (row >= start[1]) y[1][row] = sum[1];
        } else {
          forward_chain_row(data, row, x, previous1, previous2, previous3, y, start);
        }
      }
    }
    // The rest of the next block's w and r.
    while (predicted < predict_end) predict_row(w1, w2, predicted++);
    for (; formed + 4 <= quad_end; formed += 4) force_quad(md, kd, w1, w2, formed, r_next);
    for (; formed < i2; ++formed) r_next[formed] = force_row(w1, w2, formed);
  }
}

/// How far ahead the backward sweep prefetches [rows].
constexpr Index backward_prefetch_rows = 256;

/// The backward recurrence of band3_ldlt_solve for K columns, in place.
template <int K>
void backward_columns(const Band& factor, const BridgeOperator::SweepColumn* columns) {
  constexpr Index right = b + 2;  // U(j, j + d) is d · right past column j's start
  const Index n = factor.n();
  const double* data = factor.data();
  double* y[K];
  Index start[K];
  for (int c = 0; c < K; ++c) {
    y[c] = columns[c].y;
    start[c] = columns[c].start;
  }
  double previous1[K], previous2[K], previous3[K];
  // The last b rows have fewer terms.
  for (Index j = n - 1; j >= n - b; --j) {
    const double* column = data + j * (b + 1);
    for (int c = 0; c < K; ++c) {
      double sum = (j >= start[c] ? y[c][j] : 0.0) * column[0];
      for (Index d = n - 1 - j; d >= 1; --d) sum -= column[d * right] * y[c][j + d];
      y[c][j] = sum;
    }
  }
  for (int c = 0; c < K; ++c) {
    previous1[c] = y[c][n - 3];
    previous2[c] = y[c][n - 2];
    previous3[c] = y[c][n - 1];
  }
  for (Index j = n - 1 - b; j >= 0; --j) {
    const double* column = data + j * (b + 1);
    if ((j & 7) == 0 && j >= backward_prefetch_rows) {
      // The rows ahead (below): the hardware prefetcher misses streams going down.
      const Index p = j - backward_prefetch_rows;
      __builtin_prefetch(data + p * (b + 1));
      __builtin_prefetch(data + p * (b + 1) + 8);
      __builtin_prefetch(data + p * (b + 1) + 16);
      __builtin_prefetch(data + p * (b + 1) + 24);
      for (int c = 0; c < K; ++c) __builtin_prefetch(y[c] + p);
    }
    for (int c = 0; c < K; ++c) {
      // A row below the start holds +0: +0 · (1/D) = +0, the general sweep's value.
      double sum = (j >= start[c] ? y[c][j] : 0.0) * column[0];
      sum -= column[3 * right] * previous3[c];
      sum -= column[2 * right] * previous2[c];
      sum -= column[1 * right] * previous1[c];
      y[c][j] = sum;
      previous3[c] = previous2[c];
      previous2[c] = previous1[c];
      previous1[c] = sum;
    }
  }
}

}  // namespace

namespace detail {
bool portable_fused_sweeps = false;
}

void BridgeOperator::forward_sweep(const LinearPredictor* forces, const double* u, const double* v,
                                   const double* a, const SweepEntry* entries, int n_entries,
                                   const SweepColumn* columns, int n_columns) const {
  const BandDiagonals& m = *mass_diagonals_;
  const BandDiagonals& k = *stiffness_diagonals_;
  const auto with_forces = [&](auto n) {
    if (!detail::portable_fused_sweeps && has_avx2())
      forward_with_forces_pipelined<decltype(n)::value>(m, k, alpha_, beta_, *forces, u, v, a,
                                                        factor_band_, entries, n_entries, columns);
    else
      forward_with_forces<decltype(n)::value>(m, k, alpha_, beta_, *forces, u, v, a, factor_band_,
                                              entries, n_entries, columns);
  };
  const auto points = [&](auto n) {
    forward_point_columns<decltype(n)::value>(factor_band_, entries, n_entries, columns);
  };
  switch (n_columns * (forces != nullptr ? 1 : -1)) {
    case 1:
      return with_forces(std::integral_constant<int, 1>{});
    case 2:
      return with_forces(std::integral_constant<int, 2>{});
    case 3:
      return with_forces(std::integral_constant<int, 3>{});
    case 4:
      return with_forces(std::integral_constant<int, 4>{});
    case -1:
      return points(std::integral_constant<int, 1>{});
    case -2:
      return points(std::integral_constant<int, 2>{});
    case -3:
      return points(std::integral_constant<int, 3>{});
    case -4:
      return points(std::integral_constant<int, 4>{});
    default:
      throw PreconditionError("BridgeOperator::forward_sweep", std::to_string(n_columns),
                              "1 to 4 columns a sweep");
  }
}

void BridgeOperator::backward_sweep(const SweepColumn* columns, int n_columns) const {
  switch (n_columns) {
    case 1:
      return backward_columns<1>(factor_band_, columns);
    case 2:
      return backward_columns<2>(factor_band_, columns);
    case 3:
      return backward_columns<3>(factor_band_, columns);
    case 4:
      return backward_columns<4>(factor_band_, columns);
    default:
      throw PreconditionError("BridgeOperator::backward_sweep", std::to_string(n_columns),
                              "1 to 4 columns a sweep");
  }
}

}  // namespace vbi
