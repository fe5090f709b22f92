// The α-family, Bathe's composite scheme and the central difference on the undamped oscillator
// u'' + ω²u = 0, in closed form (docs/theory.md §4.3, §4.9, §4.10): the characteristic polynomial
// of each one-step amplification matrix as a function of Ω = ωΔt, its roots, and from the
// principal pair the spectral radius, the period elongation and the amplitude decay per cycle.
//
// Independent reference for the integrators (src/time/): it shares no code with include/vbi and
// is header-only. The integrators are checked against it in validation/sdof_dispersion through
// their amplification matrices, built by stepping them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <vector>

namespace vbi::reference {

using Complex = std::complex<double>;

/// What one step does to the free oscillation at Ω = ωΔt.
struct Dispersion {
  double spectral_radius = 0.0;  ///< max |λ| over every root [-]
  /// Of the principal (complex) pair λ = exp(Ω̄(−ξ̄ ± i)), where there is one:
  std::optional<double> period_elongation;  ///< T̄/T − 1 = Ω/Ω̄ − 1 [-]
  std::optional<double> amplitude_decay;    ///< 1 − |λ|^(2π/Ω̄), per cycle [-]
};

/// From the roots of the characteristic polynomial: ρ = max |λ|; the principal pair is the one
/// with the largest imaginary part (the spurious roots of the three-state schemes are real).
inline Dispersion dispersion_from_roots(const std::vector<Complex>& roots, double omega_dt) {
  Dispersion d;
  const Complex* principal = nullptr;
  for (const Complex& r : roots) {
    d.spectral_radius = std::max(d.spectral_radius, std::abs(r));
    if (std::abs(r.imag()) > 0.0 && (!principal || std::abs(r.imag()) > std::abs(principal->imag())))
      principal = &r;
  }
  if (principal) {
    const double omega_bar = std::abs(std::arg(*principal));  // per step, in (0, π)
    d.period_elongation = omega_dt / omega_bar - 1.0;
    d.amplitude_decay = 1.0 - std::pow(std::abs(*principal), 2.0 * 3.14159265358979323846 / omega_bar);
  }
  return d;
}

/// The roots of λ² − trace λ + det (a real 2 × 2 amplification matrix).
inline std::vector<Complex> quadratic_roots(double trace, double det) {
  const double half = trace / 2.0, discriminant = half * half - det;
  if (discriminant < 0.0) {
    const double imag = std::sqrt(-discriminant);
    return {Complex(half, imag), Complex(half, -imag)};
  }
  // The larger root first, the smaller from the product (no cancellation).
  const double big = half + std::copysign(std::sqrt(discriminant), half);
  return {Complex(big, 0.0), Complex(big == 0.0 ? 0.0 : det / big, 0.0)};
}

/// The roots of λ³ + b λ² + c λ + d by Cardano's formula, each polished by two Newton steps.
inline std::vector<Complex> cubic_roots(double b, double c, double d) {
  // λ = x − b/3: x³ + p x + q = 0.
  const double p = c - b * b / 3.0, q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d;
  const Complex root_of_discriminant = std::sqrt(Complex(q * q / 4.0 + p * p * p / 27.0, 0.0));
  // The larger of −q/2 ± sqrt(...) in magnitude, so that C is not lost to cancellation.
  Complex w = -q / 2.0 + root_of_discriminant;
  const Complex other = -q / 2.0 - root_of_discriminant;
  if (std::abs(other) > std::abs(w)) w = other;
  const Complex cube_root = std::abs(w) == 0.0 ? Complex(0.0, 0.0) : std::pow(w, 1.0 / 3.0);
  const Complex unity(-0.5, std::sqrt(3.0) / 2.0);  // a primitive cube root of 1
  std::vector<Complex> roots;
  Complex ck = cube_root;
  for (int k = 0; k < 3; ++k, ck *= unity) {
    const Complex x = std::abs(ck) == 0.0 ? Complex(0.0, 0.0) : ck - p / (3.0 * ck);
    Complex lambda = x - b / 3.0;
    for (int newton = 0; newton < 2; ++newton) {
      const Complex f = ((lambda + b) * lambda + c) * lambda + d;
      const Complex df = (3.0 * lambda + 2.0 * b) * lambda + c;
      if (std::abs(df) > 0.0) lambda -= f / df;
    }
    roots.push_back(lambda);
  }
  return roots;
}

/// Generalized-α with Chung & Hulbert's parameters for ρ∞ (docs/theory.md §4.3): with
/// q = (1 + ρ∞)², D = Ω² + q(2 − ρ∞),
///   D λ³ + (3ρ∞Ω² + q(4ρ∞ − 5)) λ² + (3ρ∞²Ω² + q(4 − 5ρ∞)) λ + ρ∞³Ω² + q(2ρ∞ − 1) = 0.
inline Dispersion generalized_alpha_dispersion(double rho_inf, double omega_dt) {
  const double r = rho_inf, w2 = omega_dt * omega_dt, q = (1.0 + r) * (1.0 + r);
  const double D = w2 + q * (2.0 - r);
  return dispersion_from_roots(cubic_roots((3.0 * r * w2 + q * (4.0 * r - 5.0)) / D,
                                           (3.0 * r * r * w2 + q * (4.0 - 5.0 * r)) / D,
                                           (r * r * r * w2 + q * (2.0 * r - 1.0)) / D),
                               omega_dt);
}

/// HHT-α for α ∈ [−1/3, 0] (docs/theory.md §4.3): with D = 4 + (1 − α)²(1 + α)Ω²,
///   D λ³ + ((1 − α)(2 + 3α + 3α²)Ω² − 8) λ² + ((1 + α)(1 + 3α²)Ω² + 4) λ − α(1 + α)²Ω² = 0.
inline Dispersion hht_dispersion(double alpha, double omega_dt) {
  const double a = alpha, w2 = omega_dt * omega_dt;
  const double D = 4.0 + (1.0 - a) * (1.0 - a) * (1.0 + a) * w2;
  return dispersion_from_roots(cubic_roots(((1.0 - a) * (2.0 + 3.0 * a + 3.0 * a * a) * w2 - 8.0) / D,
                                           ((1.0 + a) * (1.0 + 3.0 * a * a) * w2 + 4.0) / D,
                                           -a * (1.0 + a) * (1.0 + a) * w2 / D),
                               omega_dt);
}

/// Bathe's composite scheme for γ ∈ (0, 1) (docs/theory.md §4.9): a 2 × 2 amplification matrix
/// (the acceleration follows from u) with, for D = (γ²Ω² + 4)((1 − γ)²Ω² + (2 − γ)²),
///   trace = 2((γ⁴ − 4γ³ + 6γ² − 4)Ω² + 4(2 − γ)²)/D,  det = ((γ² − 2γ + 2)²Ω² + 4(2 − γ)²)/D.
inline Dispersion bathe_dispersion(double gamma, double omega_dt) {
  const double g = gamma, w2 = omega_dt * omega_dt;
  const double D = (g * g * w2 + 4.0) * ((1.0 - g) * (1.0 - g) * w2 + (2.0 - g) * (2.0 - g));
  const double g2 = g * g, g3 = g2 * g, g4 = g3 * g;
  const double trace = 2.0 * ((g4 - 4.0 * g3 + 6.0 * g2 - 4.0) * w2 + 4.0 * (2.0 - g) * (2.0 - g)) / D;
  const double s = g2 - 2.0 * g + 2.0;
  const double det = (s * s * w2 + 4.0 * (2.0 - g) * (2.0 - g)) / D;
  return dispersion_from_roots(quadratic_roots(trace, det), omega_dt);
}

/// The central difference (docs/theory.md §4.10): trace = 2 − Ω², det = 1.
inline Dispersion central_difference_dispersion(double omega_dt) {
  return dispersion_from_roots(quadratic_roots(2.0 - omega_dt * omega_dt, 1.0), omega_dt);
}

}  // namespace vbi::reference
