// The band solver's sweeps of a fused time step (BandBridgeSolver::forward_sweep, backward_sweep).
//
// Why: at 10⁶ DOFs the solve's recurrences are latency-bound (each row's result feeds the next:
// one product and one difference on the chain a row), while the predictor and the force product
// are bound by their loads and the memory. The forward sweep takes them in its own pass, block by
// block through buffers that stay in L1, so the predicted state and r never go to memory; the
// next blocks' product and predictor run in the chains' loop and overlap with them. Every pass
// prefetches in software: it reads more streams than the hardware prefetcher follows
// (docs/theory.md §4.8; benchmarks/README.md, "The fused step" and "The fused step's first
// pass").
//
// Every value is computed by the expressions of the separate passes, in their order: the
// predictor of LinearPredictor::predict, the force product of subtract_band_forces<3, true>
// (band_bridge_solver.cpp), the recurrences of band3_ldlt_solve (linalg/band.cpp). So the results
// are bit for bit the same (tests/large_bridge/fused_step_test.cpp compares whole histories).

#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>

#include "../linalg/double_pair.hpp"
#include "band_force_rows.hpp"
#include "vbi/core/error.hpp"
#include "vbi/coupling/band_bridge_solver.hpp"

namespace vbi {
namespace {

constexpr Index b = 3;  // the half-bandwidth of every beam's M, K and factor

/// Row j of the forward recurrence of band3_ldlt_solve for K columns with right-hand sides x,
/// the last three results of each column in `previous` (registers, once inlined); a column's rows
/// below its start are not written (they are +0). Interior: the caller knows j >= b.
template <int K, bool Interior = false>
[[gnu::always_inline]] inline void forward_chain_row(const double* factor, Index j,
                                                     const double (&x)[K], double (&previous1)[K],
                                                     double (&previous2)[K], double (&previous3)[K],
                                                     double* const (&y)[K],
                                                     const Index (&start)[K]) {
  const double* column = factor + j * (b + 1);
  for (int c = 0; c < K; ++c) {
    double sum = x[c];
    if (Interior || j >= b) {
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

/// Row j of the forward recurrence for two columns in the lanes of one register: sum holds their
/// right-hand sides; a coefficient times each column's result, the scalar products and
/// differences of forward_chain_row in its order. Returns the row's results and moves the last
/// three on. Interior: the caller knows j >= b.
template <bool Interior>
[[gnu::always_inline]] inline DoublePair forward_pair_row(const double* factor, Index j,
                                                          DoublePair sum, DoublePair& previous1,
                                                          DoublePair& previous2,
                                                          DoublePair& previous3) {
  const double* column = factor + j * (b + 1);
  const auto coefficient = [&](Index d) { return DoublePair{column[d], column[d]}; };
  if (Interior || j >= b) {
    sum -= coefficient(3) * previous3;
    sum -= coefficient(2) * previous2;
    sum -= coefficient(1) * previous1;
  } else {  // the first rows: their terms only
    if (j == 2) sum -= coefficient(2) * previous2;
    if (j >= 1) sum -= coefficient(1) * previous1;
  }
  previous3 = previous2;
  previous2 = previous1;
  previous1 = sum;
  return sum;
}

/// Takes the entries of row j into x: a point column's value, or a load added to column 0 (of a
/// sweep with forces).
struct EntryCursor {
  const BandBridgeSolver::SweepEntry* entries;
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
void forward_point_columns(const Band& factor, const BandBridgeSolver::SweepEntry* entries,
                           int n_entries, const BandBridgeSolver::SweepColumn* columns) {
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
                    const BandBridgeSolver::SweepColumn* columns, double* (&y)[K], Index (&start)[K],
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

// The kernels below are written once, on eight-lane vectors, and compiled three times through
// thin wrappers with their own target (forward_with_forces_sse2, _avx2, _avx512): every helper is
// always inlined into the wrapper, so its vectors become one AVX-512 register, two AVX ones or
// four SSE2 ones. Lane by lane they are the scalar code's IEEE products and sums: this file is
// compiled with -ffp-contract=off (CMakeLists.txt), so no product and sum is fused into an FMA.
// The helpers are always inlined: no vector crosses a call, so the ABI note does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

/// Eight doubles (vector extension, as DoublePair).
using DoubleOctet = double __attribute__((vector_size(64)));
constexpr Index lanes = 8;

[[gnu::always_inline]] inline DoubleOctet load_octet(const double* p) {
  DoubleOctet x;
  std::memcpy(&x, p, sizeof x);  // unaligned
  return x;
}

/// Interior rows i .. i + 7 of r = 0 − (M w1 + K w2), the terms in subtract_band_forces' order
/// (band_bridge_solver.cpp) in each lane.
[[gnu::always_inline]] inline void force_octet(const double* const* md, const double* const* kd,
                                               const double* __restrict w1,
                                               const double* __restrict w2, Index i,
                                               double* __restrict r) {
  DoubleOctet sum =
      load_octet(md[0] + i) * load_octet(w1 + i) + load_octet(kd[0] + i) * load_octet(w2 + i);
  for (Index d = 1; d <= b; ++d)
    sum += load_octet(md[d] + i - d) * load_octet(w1 + i - d) +
           load_octet(kd[d] + i - d) * load_octet(w2 + i - d) +
           load_octet(md[d] + i) * load_octet(w1 + i + d) +
           load_octet(kd[d] + i) * load_octet(w2 + i + d);
  const DoubleOctet result = DoubleOctet{} - sum;  // 0 − sum, as the scalar row
  std::memcpy(r + i, &result, sizeof result);
}

/// Row i of the force product's inputs w1 = 0 + α ṽ (the residual's acceleration argument is
/// zero) and w2 = ũ + β ṽ, with ũ, ṽ from LinearPredictor::predict.
[[gnu::always_inline]] inline void predict_row(const LinearPredictor& predictor, double alpha,
                                               double beta, const double* u, const double* v,
                                               const double* a, double* w1, double* w2, Index i) {
  double u_predicted, v_predicted;
  predictor.predict(u[i], v[i], a[i], u_predicted, v_predicted);
  w1[i] = 0.0 + alpha * v_predicted;
  w2[i] = u_predicted + beta * v_predicted;
}

/// Rows i .. i + 7 of w1 and w2, with LinearPredictor::predict's expressions in each lane.
[[gnu::always_inline]] inline void predict_octet(const LinearPredictor& predictor, double alpha,
                                                 double beta, const double* __restrict u,
                                                 const double* __restrict v,
                                                 const double* __restrict a, double* __restrict w1,
                                                 double* __restrict w2, Index i) {
  const DoubleOctet ui = load_octet(u + i), vi = load_octet(v + i), ai = load_octet(a + i);
  const DoubleOctet u_predicted = ui + predictor.h * vi + predictor.c_u * ai;
  const DoubleOctet v_predicted = vi + predictor.c_v * ai;
  const DoubleOctet x1 = DoubleOctet{} + alpha * v_predicted;
  const DoubleOctet x2 = u_predicted + beta * v_predicted;
  std::memcpy(w1 + i, &x1, sizeof x1);
  std::memcpy(w2 + i, &x2, sizeof x2);
}

/// Prefetches the cache lines of [p, p + count) doubles.
inline void prefetch_doubles(const double* p, Index count) {
  for (Index i = 0; i < count; i += 8) __builtin_prefetch(p + i);
}

/// What the sweep with forces reads.
struct ForcesSweep {
  const BandDiagonals& m;
  const BandDiagonals& k;
  double alpha, beta;  // Rayleigh's C = α M + β K
  const LinearPredictor& predictor;
  const double* u;
  const double* v;
  const double* a;
  const Band& factor;
  const BandBridgeSolver::SweepEntry* entries;
  int n_entries;
  const BandBridgeSolver::SweepColumn* columns;
};

/// The sweep with forces: column 0's right-hand side is the force product of the predicted
/// state. Software-pipelined by blocks of rows: while the chains run through block k, the same
/// loop forms the force product of block k + 1 and predicts block k + 2, eight rows of each a
/// turn, so the chains' latency (one product and one difference on each column's chain a row)
/// and the product's loads overlap instead of following each other. The predicted state and r
/// live in buffers that stay in L1 and never go to memory. The loop prefetches its streams in
/// software: it reads more of them than the hardware prefetcher follows.
///
/// Why the predictor runs a whole block ahead of the product: the product reads w at offsets of
/// −3 .. +3 rows, across the predictor's vector stores, which the processor cannot forward from
/// its store queue; such a load waits until the stores are written to L1, and stores are written
/// only after everything older retires — the chains, which finish last. With the predictor a few
/// rows ahead (the first version) the product waited on the chains and the loop cost the sum of
/// its parts; a block ahead, the stores are long written when the product reads them
/// (benchmarks/README.md, "The fused step's first pass").
template <int K>
[[gnu::always_inline]] inline void forward_with_forces(const ForcesSweep& sweep) {
  // Rows a block, a multiple of the lanes. Not 256: the predictor reads u, v, a 2 · block − b
  // rows ahead of the chains' stores to column 0, and at 256 rows that is 4 072 bytes. The
  // processor first matches a load against older stores by the low 12 bits of the address, and
  // u, v, a and the columns are allocations of their own, each at the same offset in its pages:
  // so every predictor load looked like one of the chains' pending stores and waited for it (a
  // step at 10⁶ DOFs 10–20 % slower than with 128, 160, 192, 224 or 320 rows, which all time
  // alike; benchmarks/README.md, "The fused step's first pass").
  constexpr Index block = 192;
  constexpr Index prefetch_ahead = 768;  // rows: the farthest prefetch (u, v, a)
  const BandDiagonals& m = sweep.m;
  const LinearPredictor& predictor = sweep.predictor;
  const double alpha = sweep.alpha, beta = sweep.beta;
  const double* __restrict u = sweep.u;
  const double* __restrict v = sweep.v;
  const double* __restrict a = sweep.a;
  const Index n = m.n();
  const double* const data = sweep.factor.data();
  double* y[K];
  Index start[K];
  const double* md[b + 1];
  const double* kd[b + 1];
  sweep_pointers(m, sweep.k, sweep.columns, y, start, md, kd);
  EntryCursor cursor{sweep.entries, sweep.n_entries};
  // The w of two blocks, alternately: block k's rows [s − b, s + block + b) (s = k · block) in
  // buffer k mod 2, w[i] at buffer[i − s + b].
  double w1_buffer[2][block + 2 * b], w2_buffer[2][block + 2 * b];
  double r_buffer[2][block];
  const auto predict_one = [&](double* w1, double* w2, Index i) {
    predict_row(predictor, alpha, beta, u, v, a, w1, w2, i);
  };
  // Row i of r = 0 − (M w1 + K w2) in subtract_band_forces' order (any row).
  const auto force_one = [&](const double* w1, const double* w2, Index i) {
    return 0.0 - band_force_row(md, kd, w1, w2, i, n, b);
  };
  // Block 0's w and r, and block 1's w, before the loop.
  {
    double* w1 = w1_buffer[0] + b;
    double* w2 = w2_buffer[0] + b;
    for (Index i = 0; i < std::min(n, block + b); ++i) predict_one(w1, w2, i);
    const Index first_end = std::min(n, block), interior_end = std::min(first_end, n - b);
    Index i = 0;
    for (; i < std::min(b, first_end); ++i) r_buffer[0][i] = force_one(w1, w2, i);
    for (; i + lanes <= interior_end; i += lanes) force_octet(md, kd, w1, w2, i, r_buffer[0]);
    for (; i < first_end; ++i) r_buffer[0][i] = force_one(w1, w2, i);
    if (block < n) {
      double* next1 = w1_buffer[1] + b - block;
      double* next2 = w2_buffer[1] + b - block;
      for (Index i = block - b; i < std::min(n, 2 * block + b); ++i) predict_one(next1, next2, i);
    }
  }
  // The chains' last three results, in registers: +0 before row 0 (two columns: in pairs).
  double previous1[K] = {}, previous2[K] = {}, previous3[K] = {};
  DoublePair pair1 = {0.0, 0.0}, pair2 = {0.0, 0.0}, pair3 = {0.0, 0.0};

  // Four rows of the chains. Most groups are plain: past the first b rows, no entry among them,
  // and column 1 (K = 2) written in all four rows or in none; they go without the per-row
  // checks, which had cost as many instructions as the rows' arithmetic.
  const auto chain_rows = [&](const double* r, Index j, Index i1) {
    const Index entry_offset = cursor.next_row() - j;  // negative: no entry left
    const bool plain = K <= 2 && j >= b && j + 4 <= i1 && (entry_offset < 0 || entry_offset >= 4) &&
                       (K != 2 || j >= start[K - 1] || j + 4 <= start[K - 1]);
    if (plain) {
      if constexpr (K == 2) {
        const auto rows = [&](auto write_column1) {
          for (Index row = j; row < j + 4; ++row) {
            const DoublePair sum =
                forward_pair_row<true>(data, row, DoublePair{r[row], 0.0}, pair1, pair2, pair3);
            y[0][row] = sum[0];
            if (decltype(write_column1)::value) y[1][row] = sum[1];
          }
        };
        if (j >= start[1])
          rows(std::true_type{});
        else
          rows(std::false_type{});
      } else if constexpr (K == 1) {
        for (Index row = j; row < j + 4; ++row) {
          const double x[1] = {r[row]};
          forward_chain_row<1, true>(data, row, x, previous1, previous2, previous3, y, start);
        }
      }
      return;
    }
    for (Index row = j; row < std::min(j + 4, i1); ++row) {
      double x[K] = {};
      x[0] = r[row];
      if (cursor.next_row() == row) cursor.take<true>(row, x);
      if constexpr (K == 2) {
        const DoublePair sum =
            forward_pair_row<false>(data, row, DoublePair{x[0], x[1]}, pair1, pair2, pair3);
        y[0][row] = sum[0];
        if (row >= start[1]) y[1][row] = sum[1];
      } else {
        forward_chain_row(data, row, x, previous1, previous2, previous3, y, start);
      }
    }
  };

  int current = 0;  // block k mod 2
  for (Index i0 = 0; i0 < n; i0 += block, current ^= 1) {
    const Index i1 = std::min(n, i0 + block), i2 = std::min(n, i1 + block),
                i3 = std::min(n, i2 + block);
    const double* r = r_buffer[current] - i0;
    double* r_next = r_buffer[current ^ 1] - i1;
    // Block k + 1's w, for its product; block k + 2's, predicted into the buffer block k's
    // product needs no more.
    const double* formed_w1 = w1_buffer[current ^ 1] + b - i1;
    const double* formed_w2 = w2_buffer[current ^ 1] + b - i1;
    double* predicted_w1 = w1_buffer[current] + b - i2;
    double* predicted_w2 = w2_buffer[current] + b - i2;
    const Index interior_end = std::min(i2, n - b);
    const Index predict_end = i2 < n ? std::min(n, i3 + b) : 0;
    Index predicted = i2 < n ? i2 - b : 0;  // the next row to predict
    Index formed = i1;                      // the next row of the product
    for (Index j = i0; j < i1; j += lanes) {
      if (j + prefetch_ahead < n) {  // a line of each stream per eight rows
        // 512 rows ahead of the chains: M, K (the product reads them a block ahead of the
        // chains) and the factor; 768 rows: u, v, a (the predictor reads them two blocks ahead).
        // The distances matter little (384 to 576 rows timed alike).
        const Index p = j + 512, q = j + prefetch_ahead;
        for (Index d = 0; d <= b; ++d) {
          __builtin_prefetch(md[d] + p);
          __builtin_prefetch(kd[d] + p);
        }
        __builtin_prefetch(u + q);
        __builtin_prefetch(v + q);
        __builtin_prefetch(a + q);
        prefetch_doubles(data + p * (b + 1), 8 * (b + 1));
      }
      if (predicted + lanes <= predict_end) {
        predict_octet(predictor, alpha, beta, u, v, a, predicted_w1, predicted_w2, predicted);
        predicted += lanes;
      } else {
        for (; predicted < predict_end; ++predicted)
          predict_one(predicted_w1, predicted_w2, predicted);
      }
      if (formed + lanes <= interior_end) {
        force_octet(md, kd, formed_w1, formed_w2, formed, r_next);
        formed += lanes;
      }
      chain_rows(r, j, i1);
      if (j + 4 < i1) chain_rows(r, j + 4, i1);
    }
    // The rest of block k + 2's w and block k + 1's r.
    while (predicted < predict_end) predict_one(predicted_w1, predicted_w2, predicted++);
    for (; formed + lanes <= interior_end; formed += lanes)
      force_octet(md, kd, formed_w1, formed_w2, formed, r_next);
    for (; formed < i2; ++formed) r_next[formed] = force_one(formed_w1, formed_w2, formed);
  }
}

/// forward_with_forces for the baseline x86-64 processor (SSE2), for AVX2 and for AVX-512.
template <int K>
void forward_with_forces_sse2(const ForcesSweep& sweep) {
  forward_with_forces<K>(sweep);
}
template <int K>
__attribute__((target("avx2"))) void forward_with_forces_avx2(const ForcesSweep& sweep) {
  forward_with_forces<K>(sweep);
}
template <int K>
__attribute__((target("avx2,avx512f"))) void forward_with_forces_avx512(const ForcesSweep& sweep) {
  forward_with_forces<K>(sweep);
}
#pragma GCC diagnostic pop

/// How far ahead the backward sweep prefetches [rows].
constexpr Index backward_prefetch_rows = 256;

/// The backward recurrence of band3_ldlt_solve for K columns, in place.
template <int K>
void backward_columns(const Band& factor, const BandBridgeSolver::SweepColumn* columns) {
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

bool runs_sweep_kernel(SweepKernel kernel) {
  // The CPU model is initialised here: this may run before the library's own constructors.
  // __builtin_cpu_supports also checks that the operating system saves the wide registers.
  // (Function-local statics: initialised once, thread-safe.)
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2") != 0);
  static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") != 0;
  switch (kernel) {
    case SweepKernel::avx512:
      return avx512;
    case SweepKernel::avx2:
      return avx2;
    default:
      return true;
  }
}

SweepKernel widest_sweep_kernel() {
  return runs_sweep_kernel(SweepKernel::avx512) ? SweepKernel::avx512
         : runs_sweep_kernel(SweepKernel::avx2) ? SweepKernel::avx2
                                                 : SweepKernel::sse2;
}

void BandBridgeSolver::forward_sweep(const LinearPredictor* forces, const double* u, const double* v,
                                   const double* a, const SweepEntry* entries, int n_entries,
                                   const SweepColumn* columns, int n_columns) const {
  const SweepKernel kernel = sweep_kernel_;
  const auto with_forces = [&](auto n) {
    constexpr int K = decltype(n)::value;
    const ForcesSweep sweep{*mass_diagonals_,
                            *stiffness_diagonals_,
                            alpha_,
                            beta_,
                            *forces,
                            u,
                            v,
                            a,
                            factor_band(),
                            entries,
                            n_entries,
                            columns};
    switch (kernel) {
      case SweepKernel::avx512:
        return forward_with_forces_avx512<K>(sweep);
      case SweepKernel::avx2:
        return forward_with_forces_avx2<K>(sweep);
      default:
        return forward_with_forces_sse2<K>(sweep);
    }
  };
  const auto points = [&](auto n) {
    forward_point_columns<decltype(n)::value>(factor_band(), entries, n_entries, columns);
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
      throw PreconditionError("BandBridgeSolver::forward_sweep", std::to_string(n_columns),
                              "1 to 4 columns a sweep");
  }
}

void BandBridgeSolver::backward_sweep(const SweepColumn* columns, int n_columns) const {
  switch (n_columns) {
    case 1:
      return backward_columns<1>(factor_band(), columns);
    case 2:
      return backward_columns<2>(factor_band(), columns);
    case 3:
      return backward_columns<3>(factor_band(), columns);
    case 4:
      return backward_columns<4>(factor_band(), columns);
    default:
      throw PreconditionError("BandBridgeSolver::backward_sweep", std::to_string(n_columns),
                              "1 to 4 columns a sweep");
  }
}

}  // namespace vbi
