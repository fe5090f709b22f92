#pragma once
/// \file
/// What no physical crossing reaches, to tell numerical growth (an unstable step) from a response:
/// the stability bound of the coupled system's highest frequency and per-DOF displacement bounds.
///
/// Highest frequency (docs/theory.md §4.5). With M = M_b ⊕ M_v and K = (K_b ⊕ K_v,susp) + Σ_i k_t,i d_i d_iᵀ,
/// d_i = e_{u_i} − N_i (the tyre spring between axle i and the deck), Weyl's inequality on
/// M^{-1/2} K M^{-1/2} gives
///   ω_max² ≤ max(ω_b,max², ω_v,max²) + Σ_i k_t,i (1/m_u,i + max_x N(x)ᵀ M_b⁻¹ N(x)),
/// with ω_v,max the vehicle's highest frequency on rigid ground (its tyres included, so the bound
/// is conservative). N ᵀM_b⁻¹N is sampled at every node and element midpoint (every few elements
/// beyond 2 000 elements).
///
/// Displacement bounds: 1000 × the larger of the static scale (the deck's deflection W L³/(48 EJ)
/// under the whole weight W at the middle of the whole length, with the smallest EJ; an axle's
/// static tyre and suspension compression) and the road's amplitude; rotations that over the
/// shortest span (deck) or axle spacing (pitch). A linear crossing amplifies its static response
/// by a few times, resonance by tens: three orders of magnitude is growth.

#include <string>

#include "vbi/coupling/traffic.hpp"
#include "vbi/linalg/sparse.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {

/// max over sampled x of N(x)ᵀ M⁻¹ N(x) [1/kg] for the beam's mass matrix.
double max_location_compliance(const BeamStructure& beam);

/// The deck's static scale under the total weight W [N], an upper estimate of its static
/// deflection [m]: W L³/(48 EJ_min) over the whole deck for a beam held vertically at both ends;
/// with other supports, the worse of each stretch between vertical restraints (W s³/(48 EJ_min))
/// and each overhang past the last one (a cantilever, W c³/(3 EJ_min)), plus W/k for the softest
/// vertical spring and W L²/k_r for the softest rotational one.
double deck_static_scale(const BeamStructure& beam, double total_weight);

/// Bounds for the deck's free DOFs: translations 1000 × scale, rotations 1000 × 3 scale / shortest
/// span (the slope at a support under a central load is 3 w_mid / L).
Vector deck_displacement_bounds(const BeamStructure& beam, double scale);

/// The vehicles' static scale: the largest static compression of a wheel of `traffic`, its
/// tyre's and its suspension's under its static load [m].
double wheel_compression_scale(const Traffic& traffic);

/// Bounds for the stacked vehicle DOFs of `traffic` for the common `scale` [m]: translations
/// 1000 × scale, a pitch that over its vehicle's closest axle spacing. A coupled system's scale is
/// the largest of the deck's, wheel_compression_scale() and the road's amplitude; with the deck's
/// left out (the vehicles alone on the road) every bound is at most the coupled system's.
Vector vehicle_displacement_bounds(const Traffic& traffic, double scale);

/// "bridge DOF 7 (deflection at x = 5.25 m)".
std::string describe_deck_dof(const BeamStructure& beam, Index dof);

/// The growth factor of the bounds (1000).
inline constexpr double growth_factor = 1000.0;

}  // namespace vbi
