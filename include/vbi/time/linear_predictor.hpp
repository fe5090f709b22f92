#pragma once
/// \file
/// The predictor Newmark and Wilson-θ share: ũ = u + h v + c_u a, ṽ = v + c_v a over one step
/// h (Newmark: h = Δt, c_u = Δt²(1/2 − β), c_v = Δt(1 − γ); Wilson-θ: h = τ = θΔt, c_u = τ²/3,
/// c_v = τ/2). A pass that needs ũ or ṽ only here and there recomputes them with predict() from
/// u, v, a: the same expression, the same bits as the stored vectors.

#include "vbi/time/integrator.hpp"

namespace vbi {

/// ũ = u + h v + c_u a, ṽ = v + c_v a.
struct LinearPredictor {
  double h = 0.0;    ///< [s]
  double c_u = 0.0;  ///< [s²]
  double c_v = 0.0;  ///< [s]
  /// T: double, or a vector-extension pair of doubles (the same operations in each lane).
  template <class T>
  void predict(T u, T v, T a, T& u_next, T& v_next) const {
    u_next = u + h * v + c_u * a;
    v_next = v + c_v * a;
  }
};

/// ũ and ṽ of the whole state in one pass, through restrict pointers: the vectors are distinct,
/// so the compiler may vectorise the loop (the same operations on each entry: the same bits as
/// LinearPredictor::predict).
inline void predict_linear(const State& state, const LinearPredictor& predictor,
                           Vector& u_predicted, Vector& v_predicted) {
  const Index n = state.u.size();
  const double* __restrict u = state.u.data();
  const double* __restrict v = state.v.data();
  const double* __restrict a = state.a.data();
  double* __restrict u_next = u_predicted.data();
  double* __restrict v_next = v_predicted.data();
  for (Index i = 0; i < n; ++i) predictor.predict(u[i], v[i], a[i], u_next[i], v_next[i]);
}

}  // namespace vbi
