#pragma once
/// \file
/// Newmark-β (Newmark 1959, J. Eng. Mech. Div. ASCE 85(EM3):67–94), acceleration form:
///   u_{n+1} = u_n + Δt v_n + Δt² [(1/2 − β) a_n + β a_{n+1}],  v_{n+1} = v_n + Δt [(1 − γ) a_n + γ
///   a_{n+1}], (M + γΔt C + βΔt² K)(t_{n+1}) a_{n+1} = f(t_{n+1}) − C ṽ − K ũ   (ũ, ṽ: the
///   predictors).
/// β = 1/4, γ = 1/2 (average acceleration, default): unconditionally stable, no numerical damping.
/// 2β < γ (e.g. linear acceleration β = 1/6): stable only for ω_max Δt ≤ 1/sqrt(γ/2 − β).

#include <limits>

#include "vbi/time/linear_predictor.hpp"

namespace vbi {

/// The options of Newmark-β (`solver.integrator = newmark`).
struct NewmarkOptions {
  double beta = 0.25;  ///< β [-], 0..1
  double gamma = 0.5;  ///< γ [-], 1/2..1
};

class Newmark final : public Integrator {
 public:
  /// Precondition (PreconditionError): 0 ≤ β ≤ 1, 1/2 ≤ γ ≤ 1.
  explicit Newmark(double beta = 0.25, double gamma = 0.5);

  /// The largest stable Δt [s] for a system whose highest circular frequency is ω_max [rad/s]
  /// (undamped bound); +infinity when 2β ≥ γ (unconditionally stable).
  double max_stable_step(double omega_max) const;

  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  std::string name() const override { return "newmark"; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }

  /// A step of dt [s]: ũ = u + Δt v + Δt²(1/2 − β) a, ṽ = v + Δt(1 − γ) a.
  LinearPredictor predictor(double dt) const {
    return {dt, dt * dt * (0.5 - beta_), dt * (1.0 - gamma_)};
  }
  /// Its effective matrix M + γΔt C + βΔt² K, solved at t + Δt for a' = f − C ṽ − K ũ; the
  /// corrector u' = ũ + βΔt² a', v' = ṽ + γΔt a' takes the same weights.
  EffectiveCoefficients coefficients(double dt) const {
    return {1.0, gamma_ * dt, beta_ * dt * dt};
  }

 private:
  double beta_, gamma_;
  Vector u_predicted_, v_predicted_, zero_, rhs_;
};

}  // namespace vbi
