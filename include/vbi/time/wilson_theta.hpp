#pragma once
/// \file
/// Wilson-θ (Wilson, Farhoomand & Bathe 1973; Bathe & Wilson 1973, EESD 1:283–291).
/// Linear acceleration over [t, t + θΔt]; equilibrium enforced at t + θΔt with the system's
/// operators and load evaluated there (for a vehicle: contact positions at t + θΔt), then the
/// acceleration is interpolated back to t + Δt. Unconditionally stable for θ ≥ (1+√3)/2; second
/// order. θ = 1.420815 minimises the spectral radius at Ω → ∞ (0.521). docs/theory.md §4.1.

#include "vbi/time/integrator.hpp"

namespace vbi {

/// The options of Wilson-θ (`solver.integrator = wilson`).
struct WilsonOptions {
  double theta = 1.420815;  ///< θ [-], >= (1 + √3)/2
};

class WilsonTheta final : public Integrator {
 public:
  static constexpr double default_theta = 1.420815;  ///< = WilsonOptions{}.theta
  static double stability_limit();                   ///< (1 + √3)/2

  /// Precondition (PreconditionError): θ at or above the stability limit.
  explicit WilsonTheta(double theta = default_theta);

  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  bool last_step_checked_finite() const override { return fused_; }
  std::string name() const override { return "wilson"; }
  double theta() const { return theta_; }

 private:
  double theta_;
  bool fused_capable_ = false;  ///< the system's has_fused_step() at resume()
  bool fused_ = false;          ///< whether the last step was the system's fused step
  Vector u_predicted_, v_predicted_, zero_, rhs_, a_theta_;
};

}  // namespace vbi
