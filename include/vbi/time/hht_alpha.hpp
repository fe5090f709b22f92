#pragma once
/// \file
/// HHT-α (Hilber, Hughes & Taylor 1977, Earthquake Eng. Struct. Dyn. 5:283–292): Newmark's
/// updates with the elastic and damping forces averaged between the steps,
///   M a_{n+1} + (1 + α)(C v_{n+1} + K u_{n+1}) − α (C v_n + K u_n) = f(t_{n+1+α}),
///   α ∈ [−1/3, 0],  γ = 1/2 − α,  β = (1 − α)²/4,
/// the generalized-α method (generalized_alpha.hpp) with α_m = 0 and α_f = −α: one integrator
/// class, these parameters. Second order, unconditionally stable, spectral radius at Ω → ∞
/// ρ∞ = (1 + α)/(1 − α) (1 at α = 0: average acceleration; 1/2 at α = −1/3). docs/theory.md §4.3.

#include "vbi/time/generalized_alpha.hpp"

namespace vbi {

/// The options of HHT-α (`solver.integrator = hht`).
struct HhtOptions {
  double alpha = -0.1;  ///< α [-], −1/3..0
};

/// The α-method parameters of HHT-α with this α (PreconditionError outside [−1/3, 0]).
AlphaParameters hht_parameters(double alpha);

/// HHT-α's spectral radius at Ω → ∞, (1 + α)/(1 − α) [-].
double hht_spectral_radius_at_infinity(double alpha);

}  // namespace vbi
