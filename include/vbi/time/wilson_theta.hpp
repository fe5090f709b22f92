#pragma once
/// \file
/// Wilson-θ (Wilson, Farhoomand & Bathe 1973; Bathe & Wilson 1973, EESD 1:283–291).
/// Linear acceleration over [t, t + θΔt]; equilibrium enforced at t + θΔt with the system's
/// operators and load evaluated there (for a vehicle: contact positions at t + θΔt), then the
/// acceleration is interpolated back to t + Δt. Unconditionally stable for θ ≥ (1+√3)/2; second
/// order. θ = 1.420815 minimises the spectral radius at Ω → ∞ (0.521). docs/theory.md §4.1.

#include "vbi/time/linear_predictor.hpp"

namespace vbi {

/// The options of Wilson-θ (`solver.integrator = wilson`).
struct WilsonOptions {
  double theta = 1.420815;  ///< θ [-], >= (1 + √3)/2
};

class WilsonTheta final : public Integrator {
 public:
  static constexpr double default_theta = 1.420815;  ///< = WilsonOptions{}.theta
  static double stability_limit();                   ///< (1 + √3)/2
  /// 10: past θ ≈ 2 the method only loses accuracy (its period error grows with θ), and a θ of
  /// 1e308 made τ = θΔt infinite; a larger θ is a typing error.
  static double largest_theta() { return 10.0; }

  /// Precondition (PreconditionError): θ at or above the stability limit.
  explicit WilsonTheta(double theta = default_theta);

  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  std::string name() const override { return "wilson"; }
  double theta() const { return theta_; }

  /// A step of dt [s] over τ = θΔt: ũ = u + τ v + τ²/3 a, ṽ = v + τ/2 a.
  LinearPredictor predictor(double dt) const {
    const double tau = theta_ * dt;
    return {tau, tau * tau / 3.0, tau / 2.0};
  }
  /// Its effective matrix M + τ/2 C + τ²/6 K, solved at t + τ.
  EffectiveCoefficients coefficients(double dt) const {
    const double tau = theta_ * dt;
    return {1.0, tau / 2.0, tau * tau / 6.0};
  }

 private:
  double theta_;
  Vector u_predicted_, v_predicted_, zero_, rhs_, a_theta_;
};

}  // namespace vbi
