#include "vbi/time/generalized_alpha.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

AlphaParameters chung_hulbert_parameters(double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0))
    throw PreconditionError("chung_hulbert_parameters", "rho_inf = " + format_number(rho_inf),
                            "must satisfy 0 <= rho_inf <= 1");
  AlphaParameters p;
  p.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  p.alpha_f = rho_inf / (rho_inf + 1.0);
  p.gamma = 0.5 - p.alpha_m + p.alpha_f;
  const double one = 1.0 - p.alpha_m + p.alpha_f;
  p.beta = one * one / 4.0;
  return p;
}

GeneralizedAlpha::GeneralizedAlpha(const AlphaParameters& parameters, std::string name)
    : p_(parameters), name_(std::move(name)) {
  const bool finite = std::isfinite(p_.alpha_m) && std::isfinite(p_.alpha_f) &&
                      std::isfinite(p_.beta) && std::isfinite(p_.gamma);
  if (!finite || !(p_.alpha_m < 1.0) || !(p_.alpha_f < 1.0) || !(p_.beta > 0.0))
    throw PreconditionError(name_,
                            "alpha_m = " + format_number(p_.alpha_m) +
                                ", alpha_f = " + format_number(p_.alpha_f) +
                                ", beta = " + format_number(p_.beta),
                            "must be finite with alpha_m < 1, alpha_f < 1 and beta > 0");
}

void GeneralizedAlpha::resume(SecondOrderSystem& system, State& state) {
  (void)state;  // a is taken as given: the algorithmic acceleration is the method's whole state
  const Index n = system.n_dofs();
  u_between_.setZero(n);
  v_between_.setZero(n);
  a_between_.setZero(n);
  zero_.setZero(n);
  rhs_.setZero(n);
  a_next_.setZero(n);
}

void GeneralizedAlpha::step(SecondOrderSystem& system, double dt, State& state) {
  // With u_{n+1} = ũ + βΔt² a_{n+1}, v_{n+1} = ṽ + γΔt a_{n+1}, the balance at n + 1 − α is
  //   (1−α_m) M a_{n+1} + (1−α_f)(γΔt C + βΔt² K) a_{n+1} = f − M α_m a_n − C v̂ − K û,
  //   û = (1−α_f) ũ + α_f u_n,  v̂ = (1−α_f) ṽ + α_f v_n:
  // the residual at (û, v̂, α_m a_n), one solve. Each update is one pass over its vectors,
  // through restrict pointers (the vectors are distinct: the compiler may vectorise; the same
  // operations on each entry give the same bits).
  const Index n = state.u.size();
  const LinearPredictor predictor = this->predictor(dt);
  const EffectiveCoefficients c = coefficients(dt);
  const double t_between = state.t + (1.0 - p_.alpha_f) * dt;
  const double new_weight = 1.0 - p_.alpha_f, old_weight = p_.alpha_f, alpha_m = p_.alpha_m;
  const bool inertia_between = alpha_m != 0.0;  // HHT-α: no old inertia, no pass for it
  {
    const double* __restrict u = state.u.data();
    const double* __restrict v = state.v.data();
    const double* __restrict a = state.a.data();
    double* __restrict u_between = u_between_.data();
    double* __restrict v_between = v_between_.data();
    for (Index i = 0; i < n; ++i) {
      double u_predicted, v_predicted;
      predictor.predict(u[i], v[i], a[i], u_predicted, v_predicted);
      u_between[i] = new_weight * u_predicted + old_weight * u[i];
      v_between[i] = new_weight * v_predicted + old_weight * v[i];
    }
    if (inertia_between) {
      double* __restrict a_between = a_between_.data();
      for (Index i = 0; i < n; ++i) a_between[i] = alpha_m * a[i];
    }
  }
  system.residual(t_between, u_between_, v_between_, inertia_between ? a_between_ : zero_, rhs_);
  system.solve(c, t_between, rhs_, a_next_);
  {
    const double bu = p_.beta * dt * dt, bv = p_.gamma * dt;
    double* __restrict u = state.u.data();
    double* __restrict v = state.v.data();
    const double* __restrict a = state.a.data();
    const double* __restrict a_next = a_next_.data();
    FiniteCheck check;  // in this pass: the new values are in registers
    for (Index i = 0; i < n; ++i) {
      double u_predicted, v_predicted;
      predictor.predict(u[i], v[i], a[i], u_predicted, v_predicted);
      const double u_next = u_predicted + bu * a_next[i], v_next = v_predicted + bv * a_next[i];
      u[i] = u_next;
      v[i] = v_next;
      check.add(u_next);
      check.add(v_next);
      check.add(a_next[i]);
    }
    state.a.swap(a_next_);
    check.require_finite();
  }
  state.t += dt;
  ++state.step;
}

}  // namespace vbi
