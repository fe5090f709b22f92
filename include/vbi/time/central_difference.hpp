#pragma once
/// \file
/// The explicit central difference method:
///   u_{n+1} = u_n + Δt v_n + Δt²/2 a_n,
///   (M + Δt/2 C) a_{n+1} = f(t_{n+1}) − K u_{n+1} − C (v_n + Δt/2 a_n),
///   v_{n+1} = v_n + Δt/2 (a_n + a_{n+1}),
/// equivalent to u_{n+1} − 2u_n + u_{n−1} = Δt² a_n with v_n the centred difference (Newmark
/// β = 0, γ = 1/2). The displacement is explicit: the effective matrix has no stiffness. Second
/// order, no algorithmic damping, and stable only for ω_max Δt ≤ 2 (with viscous damping too,
/// the velocity being implicit): the crossing refuses a larger step before it runs.
/// docs/theory.md §4.10.

#include "vbi/time/linear_predictor.hpp"

namespace vbi {

/// The options of the central difference (`solver.integrator = central_difference`): none.
struct CentralDifferenceOptions {};

class CentralDifference final : public Integrator {
 public:
  /// The largest stable Δt [s] for a system whose highest circular frequency is ω_max [rad/s]:
  /// 2/ω_max.
  static double max_stable_step(double omega_max) { return 2.0 / omega_max; }

  void resume(SecondOrderSystem& system, State& state) override;
  void step(SecondOrderSystem& system, double dt, State& state) override;
  std::string name() const override { return "central_difference"; }

  /// A step of dt [s]: u_{n+1} = ũ = u + Δt v + Δt²/2 a, ṽ = v + Δt/2 a.
  static LinearPredictor predictor(double dt) { return {dt, 0.5 * dt * dt, 0.5 * dt}; }
  /// Its effective matrix M + Δt/2 C, solved at t + Δt.
  static EffectiveCoefficients coefficients(double dt) { return {1.0, 0.5 * dt, 0.0}; }

 private:
  Vector u_next_, v_predicted_, zero_, rhs_, a_next_;
};

}  // namespace vbi
