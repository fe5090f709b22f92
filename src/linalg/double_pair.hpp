#pragma once
/// \file
/// Two doubles in one SSE2 register, through GCC's and Clang's vector extension: portable, and
/// lane by lane the same IEEE operations as the scalar code, so the same bits. For the loops the
/// compiler cannot vectorise itself (rows of a band product, masks of a comparison).

#include <cstring>

namespace vbi {

using DoublePair = double __attribute__((vector_size(16)));
using MaskPair = long long __attribute__((vector_size(16)));  ///< a comparison's result

inline DoublePair load_pair(const double* p) {
  DoublePair x;
  std::memcpy(&x, p, sizeof x);  // unaligned
  return x;
}

inline void store_pair(double* p, DoublePair x) { std::memcpy(p, &x, sizeof x); }

}  // namespace vbi
