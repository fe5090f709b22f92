#pragma once
/// \file
/// Whether Wilson-θ's step resolves the contact of a stiff tyre (docs/theory.md §4.11). Wilson-θ
/// is stable for any step, but where a tyre's mode sqrt(k_t / m_u) is far faster than the step,
/// the contact force it reports at t + Δt is extrapolated from equilibrium at t + θΔt: at a kink
/// of the wheel's path (the deflected deck's slope where a wheel rolls onto it, a jump ΔV of the
/// path's vertical velocity) the extrapolation overshoots the exact response m_u ω ΔV by a factor
/// that grows like ωΔt, and the force error like k_t Δt ΔV. A tyre of 1e14 N/m at Δt = 1 ms gave
/// contact forces of 2e7 N against axle loads of 8.6e4 N (Newmark and fine steps do not).

#include "vbi/analysis/scenario.hpp"
#include "vbi/coupling/traffic.hpp"

namespace vbi {

/// The largest contact force of an undamped tyre and axle (stiffness k, mass m, ω = sqrt(k/m))
/// under Wilson-θ with step Δt, after its path's vertical velocity jumps by ΔV, over the kink's
/// phase within a step, relative to the exact response's amplitude m ω ΔV: ≤ 1 while the step
/// resolves the mode (Ω = ωΔt ≲ 3.5 at θ = 1.420815), then ≈ c_θ Ω (c = 0.23 at θ = 1.420815).
/// Computed by integrating that single-DOF problem with Wilson-θ's own formulas.
double wilson_kink_overshoot(double theta, double omega_dt);

/// The jump of a wheel path's vertical velocity where it rolls onto the deck [m/s]: the fastest
/// vehicle's speed times the slope at the support of the longest span under the whole traffic's
/// weight at mid-span, W L² / (16 EJ) with the smallest EJ (its damage factors below 1 taken).
double deck_entry_kink_speed(const Scenario& s, const Traffic& traffic, double end_time);

/// The worst-resolved tyre of a crossing under Wilson-θ.
struct ContactResolution {
  int wheel = -1;                 ///< index into the traffic's wheels; -1: none is unresolved
  double omega_dt = 0.0;          ///< ω Δt of its tyre mode, ω = sqrt(k_t / m_u)
  double force_error = 0.0;       ///< the extrapolation's excess over the exact response [N]
  double static_load = 0.0;       ///< the wheel's static load W [N]
  double largest_step = 0.0;      ///< the largest Δt whose excess is <= W [s]
};

/// The wheel whose estimated force excess (wilson_kink_overshoot − 1) m_u ω ΔV most exceeds its
/// static load at the scenario's step, or wheel = -1 when none does (or the integrator is not
/// Wilson-θ).
ContactResolution contact_resolution(const Scenario& s, const Traffic& traffic, double end_time);

/// Throws SpecError(solver.dt) naming the wheel, its ω Δt, the estimated error and the largest
/// step that resolves it, when contact_resolution finds a wheel.
void check_contact_resolved(const Scenario& s, const Traffic& traffic, double end_time);

}  // namespace vbi
