#pragma once
/// \file
/// The generalized-α method (Chung & Hulbert 1993, J. Appl. Mech. 60:371–375): Newmark's
/// updates
///   u_{n+1} = u_n + Δt v_n + Δt² [(1/2 − β) a_n + β a_{n+1}],
///   v_{n+1} = v_n + Δt [(1 − γ) a_n + γ a_{n+1}],
/// with equilibrium enforced between the steps, inertia at n + 1 − α_m and the rest at
/// n + 1 − α_f (x_{n+1−α} = (1 − α) x_{n+1} + α x_n), the system and its load evaluated at
/// t_n + (1 − α_f) Δt:
///   M a_{n+1−α_m} + C v_{n+1−α_f} + K u_{n+1−α_f} = f(t_{n+1−α_f}).
/// Chung & Hulbert's parameters from the spectral radius at Ω → ∞, ρ∞ ∈ [0, 1]:
///   α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = 1/2 − α_m + α_f, β = (1 − α_m + α_f)²/4:
/// second order, unconditionally stable, the least low-frequency damping for its ρ∞. HHT-α is the
/// same method with α_m = 0 (hht_alpha.hpp). docs/theory.md §4.3.
///
/// The state's a is the algorithmic acceleration: it approximates ü(t_n + (α_m − α_f) Δt) to
/// second order, so as ü(t_n) it is first order unless α_m = α_f (ρ∞ = 1).

#include "vbi/time/linear_predictor.hpp"

namespace vbi {

/// The four parameters of an α-method step (the class comment's equations).
struct AlphaParameters {
  double alpha_m = 0.0;  ///< α_m [-]
  double alpha_f = 0.0;  ///< α_f [-]
  double beta = 0.25;    ///< β [-]
  double gamma = 0.5;    ///< γ [-]
};

/// The options of generalized-α (`solver.integrator = generalized_alpha`).
struct GeneralizedAlphaOptions {
  double rho_inf = 0.8;  ///< spectral radius at Ω → ∞, ρ∞ [-], 0..1
};

/// Chung & Hulbert's parameters for ρ∞ (PreconditionError outside [0, 1]).
AlphaParameters chung_hulbert_parameters(double rho_inf);

class GeneralizedAlpha final : public Integrator {
 public:
  /// `name`: what name() reports (the registry's name of the family member). Precondition
  /// (PreconditionError): α_m < 1, α_f < 1 (a step must weigh the new state), finite.
  explicit GeneralizedAlpha(const AlphaParameters& parameters,
                            std::string name = "generalized_alpha");

  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  std::string name() const override { return name_; }
  const AlphaParameters& parameters() const { return p_; }

  /// Where a step evaluates the system, in steps past t_n: 1 − α_f.
  double evaluation_lead() const { return 1.0 - p_.alpha_f; }
  /// A step of dt [s]: Newmark's predictors ũ = u + Δt v + Δt²(1/2 − β) a, ṽ = v + Δt(1 − γ) a.
  LinearPredictor predictor(double dt) const {
    return {dt, dt * dt * (0.5 - p_.beta), dt * (1.0 - p_.gamma)};
  }
  /// Its effective matrix (1 − α_m) M + (1 − α_f) γΔt C + (1 − α_f) βΔt² K, solved at
  /// t_n + (1 − α_f)Δt for a_{n+1}.
  EffectiveCoefficients coefficients(double dt) const {
    return {1.0 - p_.alpha_m, (1.0 - p_.alpha_f) * p_.gamma * dt,
            (1.0 - p_.alpha_f) * p_.beta * dt * dt};
  }

 private:
  AlphaParameters p_;
  std::string name_;
  Vector u_between_, v_between_, a_between_, zero_, rhs_, a_next_;
};

}  // namespace vbi
