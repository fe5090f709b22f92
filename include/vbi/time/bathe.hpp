#pragma once
/// \file
/// Bathe's composite scheme (Bathe & Baig 2005, Comput. Struct. 83:2513–2524; Bathe 2007,
/// Comput. Struct. 85:437–445). A step of Δt in two sub-steps:
///  1. the trapezoidal rule (Newmark β = 1/4, γ = 1/2) from t_n to t_n + γΔt, equilibrium there;
///  2. the three-point backward Euler formula through t_n, t_n + γΔt and t_{n+1},
///       v_{n+1} = c₁ u_n + c₂ u_{n+γ} + c₃ u_{n+1},  a_{n+1} = c₁ v_n + c₂ v_{n+γ} + c₃ v_{n+1},
///       c₁ = (1 − γ)/(γΔt), c₂ = −1/((1 − γ)γΔt), c₃ = (2 − γ)/((1 − γ)Δt),
///     equilibrium at t_{n+1}.
/// Second order, unconditionally stable and L-stable (spectral radius → 0 as Ω → ∞) for any
/// γ ∈ (0, 1); γ = 1/2 is Bathe's. Each sub-step solves with its own effective matrix (they
/// coincide only for γ = 2 − √2): the integrator asks the system to keep both factorisations.
/// docs/theory.md §4.9.

#include "vbi/time/linear_predictor.hpp"

namespace vbi {

/// The options of Bathe's composite scheme (`solver.integrator = bathe`).
struct BatheOptions {
  double gamma = 0.5;  ///< the first sub-step's fraction of Δt, γ [-], in (0, 1)
};

class BatheComposite final : public Integrator {
 public:
  /// Precondition (PreconditionError): 0 < γ < 1.
  explicit BatheComposite(double gamma = 0.5);

  /// Sizes the work space and asks `system` to keep the two sub-steps' factorisations.
  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  std::string name() const override { return "bathe"; }
  double gamma() const { return gamma_; }

  /// The trapezoidal sub-step over γΔt: M + (γΔt/2) C + (γΔt/2)² K, solved at t_n + γΔt.
  EffectiveCoefficients first_coefficients(double dt) const {
    const double h = 0.5 * gamma_ * dt;
    return {1.0, h, h * h};
  }
  /// The backward sub-step: M + C/c₃ + K/c₃², solved at t_{n+1}.
  EffectiveCoefficients second_coefficients(double dt) const {
    const double h = (1.0 - gamma_) * dt / (2.0 - gamma_);  // 1/c₃
    return {1.0, h, h * h};
  }

 private:
  double gamma_;
  Vector u_predicted_, v_predicted_, zero_, rhs_, a_between_;
};

}  // namespace vbi
