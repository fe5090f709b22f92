#pragma once
/// \file
/// Rayleigh damping C = α M + β K, with α, β chosen so that two modes get prescribed damping
/// ratios (docs/theory.md §2.3; Chopra, Dynamics of Structures, §11.4).

#include "vbi/linalg/sparse.hpp"

namespace vbi {

struct RayleighCoefficients {
  double alpha = 0.0;  ///< mass-proportional coefficient α [1/s]
  double beta = 0.0;   ///< stiffness-proportional coefficient β [s]
};

/// What the user asks for: ratio ζ on modes i and j (`bridge.damping_ratio`,
/// `bridge.damping_modes`).
struct RayleighSpec {
  double damping_ratio = 0.03;  ///< ζ [-], 0 <= ζ < 1
  int mode_i = 1;               ///< 1-based mode number
  int mode_j = 2;               ///< 1-based, != mode_i
};

/// Two different modes, numbered from 1: SpecError(bridge_damping_modes).
void validate(const RayleighSpec& spec);

/// α, β giving ζ_i at ω_i and ζ_j at ω_j [rad/s] (ω_i != ω_j):
/// [α; β] = 2 ω_i ω_j/(ω_j² − ω_i²) · [ω_j −ω_i; −1/ω_j 1/ω_i] · [ζ_i; ζ_j].
RayleighCoefficients rayleigh_coefficients(double omega_i, double omega_j, double zeta_i,
                                           double zeta_j);

/// Modal damping ratio of a Rayleigh-damped mode: ζ(ω) = α/(2ω) + βω/2 [-].
double rayleigh_damping_ratio(const RayleighCoefficients& c, double omega);

/// C = α M + β K (same sparsity as K + M).
SparseMatrix rayleigh_damping_matrix(const RayleighCoefficients& c, const SparseMatrix& mass,
                                     const SparseMatrix& stiffness);

}  // namespace vbi
