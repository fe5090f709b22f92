#pragma once
// The rows of the band path's force product M w1 + K w2 (symmetric bands held by diagonals,
// BandDiagonals: md[d][i] = M(i, i + d)), shared by BandBridgeSolver's product and the fused
// step's sweeps, which must add the same terms in the same order (the same bits). Row i is
//   diagonal + Σ_{d=1..b} (M_d[i−d] w1[i−d] + K_d[i−d] w2[i−d] + M_d[i] w1[i+d] + K_d[i] w2[i+d]),
// added in that order; the first and last b rows take only their terms.

#include <algorithm>

#include "../linalg/double_pair.hpp"
#include "vbi/linalg/sparse.hpp"

namespace vbi {

/// Row i (any of the n rows) of M w1 + K w2, half-bandwidth b.
inline double band_force_row(const double* const* md, const double* const* kd, const double* w1,
                             const double* w2, Index i, Index n, Index b) {
  double sum = md[0][i] * w1[i] + kd[0][i] * w2[i];
  if (i >= b && i + b < n) {
    for (Index d = 1; d <= b; ++d)
      sum += md[d][i - d] * w1[i - d] + kd[d][i - d] * w2[i - d] + md[d][i] * w1[i + d] +
             kd[d][i] * w2[i + d];
  } else {
    for (Index d = 1; d <= std::min(b, i); ++d)
      sum += md[d][i - d] * w1[i - d] + kd[d][i - d] * w2[i - d];
    for (Index d = 1; d <= std::min(b, n - 1 - i); ++d)
      sum += md[d][i] * w1[i + d] + kd[d][i] * w2[i + d];
  }
  return sum;
}

/// Interior rows i, i + 1 (b <= i, i + 1 + b < n) in the lanes of one SSE2 register.
inline DoublePair band_force_pair(const double* const* md, const double* const* kd,
                                  const double* w1, const double* w2, Index i, Index b) {
  DoublePair sum =
      load_pair(md[0] + i) * load_pair(w1 + i) + load_pair(kd[0] + i) * load_pair(w2 + i);
  for (Index d = 1; d <= b; ++d)
    sum += load_pair(md[d] + i - d) * load_pair(w1 + i - d) +
           load_pair(kd[d] + i - d) * load_pair(w2 + i - d) +
           load_pair(md[d] + i) * load_pair(w1 + i + d) +
           load_pair(kd[d] + i) * load_pair(w2 + i + d);
  return sum;
}

}  // namespace vbi
