#pragma once
/// \file
/// The predictor Newmark, Wilson-θ and Bathe share (and, below, Newmark's and Bathe's
/// corrector): ũ = u + h v + c_u a, ṽ = v + c_v a over one step h (Newmark: h = Δt, c_u = Δt²(1/2 − β), c_v = Δt(1 − γ); Wilson-θ: h = τ = θΔt, c_u = τ²/3,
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

/// The corrector Newmark and Bathe's sub-steps share, u = ũ + b_u a, v = ṽ + b_v a, in one pass
/// through restrict pointers, with the finiteness check of the new values in the same pass
/// (they are in registers there). Throws NumericalError for a value no longer finite.
inline void correct_linear(const Vector& u_predicted, const Vector& v_predicted, const Vector& a,
                           double b_u, double b_v, Vector& u_out, Vector& v_out) {
  const Index n = u_out.size();
  double* __restrict u = u_out.data();
  double* __restrict v = v_out.data();
  const double* __restrict accel = a.data();
  const double* __restrict u_tilde = u_predicted.data();
  const double* __restrict v_tilde = v_predicted.data();
  FiniteCheck check;
  for (Index i = 0; i < n; ++i) {
    const double u_next = u_tilde[i] + b_u * accel[i], v_next = v_tilde[i] + b_v * accel[i];
    u[i] = u_next;
    v[i] = v_next;
    check.add(u_next);
    check.add(v_next);
    check.add(accel[i]);
  }
  check.require_finite();
}

}  // namespace vbi
