#pragma once
/// \file
/// Newmark-β (Newmark 1959, J. Eng. Mech. Div. ASCE 85(EM3):67–94), acceleration form:
///   u_{n+1} = u_n + Δt v_n + Δt² [(1/2 − β) a_n + β a_{n+1}],  v_{n+1} = v_n + Δt [(1 − γ) a_n + γ
///   a_{n+1}], (M + γΔt C + βΔt² K)(t_{n+1}) a_{n+1} = f(t_{n+1}) − C ṽ − K ũ   (ũ, ṽ: the
///   predictors).
/// β = 1/4, γ = 1/2 (average acceleration, default): unconditionally stable, no numerical damping.
/// 2β < γ (e.g. linear acceleration β = 1/6): stable only for ω_max Δt ≤ 1/sqrt(γ/2 − β).

#include <limits>

#include "vbi/time/integrator.hpp"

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
  bool last_step_checked_finite() const override { return fused_; }
  std::string name() const override { return "newmark"; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }

 private:
  double beta_, gamma_;
  bool fused_capable_ = false;  ///< the system's has_fused_step() at resume()
  bool fused_ = false;          ///< whether the last step was the system's fused step
  Vector u_predicted_, v_predicted_, zero_, rhs_;
};

}  // namespace vbi
