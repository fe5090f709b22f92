#pragma once
/// \file
/// x −= Σ_t s_t c_t over a few columns c_t, one pass over x per four columns.

#include "double_pair.hpp"
#include "vbi/linalg/sparse.hpp"

namespace vbi {

/// x −= s_0 c_0, then −= s_1 c_1, … (columns c_t of length n): the updates `x -= s * c` one after
/// another, in one pass over x with each entry's differences in the same order (the same bits).
inline void subtract_scaled_columns(double* x, Index n, const double* scales,
                                    const double* const* columns, int n_columns) {
  int t = 0;
  // Four columns a pass, their scales in registers; then the rest one at a time.
  for (; t + 4 <= n_columns; t += 4) {
    const DoublePair s0 = {scales[t], scales[t]}, s1 = {scales[t + 1], scales[t + 1]},
                     s2 = {scales[t + 2], scales[t + 2]}, s3 = {scales[t + 3], scales[t + 3]};
    const double *c0 = columns[t], *c1 = columns[t + 1], *c2 = columns[t + 2], *c3 = columns[t + 3];
    Index i = 0;
    for (; i + 2 <= n; i += 2) {
      DoublePair sum = load_pair(x + i);
      sum = sum - s0 * load_pair(c0 + i);
      sum = sum - s1 * load_pair(c1 + i);
      sum = sum - s2 * load_pair(c2 + i);
      sum = sum - s3 * load_pair(c3 + i);
      store_pair(x + i, sum);
    }
    for (; i < n; ++i) {
      x[i] -= scales[t] * c0[i];
      x[i] -= scales[t + 1] * c1[i];
      x[i] -= scales[t + 2] * c2[i];
      x[i] -= scales[t + 3] * c3[i];
    }
  }
  for (; t < n_columns; ++t)
    for (Index i = 0; i < n; ++i) x[i] -= scales[t] * columns[t][i];
}

}  // namespace vbi
