// Generalized-α (vbi/time/generalized_alpha.hpp): Chung & Hulbert's parameters, its order on the
// oscillator of docs/theory.md §4.4, what its acceleration approximates, resume to the bit.
// (Spectral radius, period elongation and amplitude decay against the closed form:
// validation/sdof_dispersion.)
#include "vbi/time/generalized_alpha.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../support/integrator_checks.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

TEST_CASE("generalized-alpha: Chung and Hulbert's parameters from rho_inf", "[time]") {
  // ρ∞ = 1: α_m = α_f = 1/2, γ = 1/2, β = 1/4 (the trapezoidal rule, balanced at midstep).
  const AlphaParameters one = chung_hulbert_parameters(1.0);
  CHECK(one.alpha_m == 0.5);
  CHECK(one.alpha_f == 0.5);
  CHECK(one.gamma == 0.5);
  CHECK(one.beta == 0.25);
  // ρ∞ = 0 (asymptotic annihilation): α_m = −1, α_f = 0, γ = 3/2, β = 1.
  const AlphaParameters zero = chung_hulbert_parameters(0.0);
  CHECK(zero.alpha_m == -1.0);
  CHECK(zero.alpha_f == 0.0);
  CHECK(zero.gamma == 1.5);
  CHECK(zero.beta == 1.0);
  // Second order for every ρ∞: γ = 1/2 − α_m + α_f; unconditional stability: β = 1/(1 + ρ∞)².
  const AlphaParameters p = chung_hulbert_parameters(0.8);
  CHECK(p.gamma == Approx(0.5 - p.alpha_m + p.alpha_f).epsilon(1e-15));
  CHECK(p.beta == Approx(1.0 / (1.8 * 1.8)).epsilon(1e-15));
  CHECK_THROWS_AS(chung_hulbert_parameters(1.1), PreconditionError);
  CHECK_THROWS_AS(chung_hulbert_parameters(-0.1), PreconditionError);
  CHECK_THROWS_AS(GeneralizedAlpha(AlphaParameters{1.0, 0.5, 0.25, 0.5}), PreconditionError);
}

TEST_CASE("generalized-alpha: second order in dt for every rho_inf", "[time]") {
  // Measured 1.953, 1.993, 1.999, 1.999: at ρ∞ = 0 the 100-step run is not yet asymptotic (its
  // damping ξ̄ = Ω³/2 is the family's largest).
  for (const double rho : {0.0, 0.5, 0.8, 1.0}) {
    GeneralizedAlpha integrator(chung_hulbert_parameters(rho));
    INFO("rho_inf " << rho);
    CHECK(test::observed_order(integrator) > (rho == 0.0 ? 1.9 : 1.95));
    CHECK(test::observed_order(integrator) < 2.05);
  }
}

TEST_CASE("generalized-alpha: its acceleration is u'' at t + (alpha_m - alpha_f) dt to second order",
          "[time]") {
  // On u'' + ω²u = 0 from u = 1: ü(t) = −ω² cos ωt. With ρ∞ = 0.8, α_m − α_f = −1/9: a_n as ü(t_n)
  // is first order (the error halves with Δt), as ü(t_n − Δt/9) second order (it quarters).
  const double omega = 2 * M_PI, t_end = 1.125;
  const AlphaParameters p = chung_hulbert_parameters(0.8);
  const auto errors = [&](int n_steps) {
    test::DenseSystem sdof = test::oscillator(omega);
    GeneralizedAlpha integrator(p);
    State s;
    s.u = Vector::Constant(1, 1.0);
    s.v = Vector::Zero(1);
    integrator.initialize(sdof, s);
    const double dt = t_end / n_steps;
    for (int i = 0; i < n_steps; ++i) integrator.step(sdof, dt, s);
    const double at_t = -omega * omega * std::cos(omega * t_end);
    const double shifted =
        -omega * omega * std::cos(omega * (t_end + (p.alpha_m - p.alpha_f) * dt));
    return std::pair<double, double>{std::abs(s.a[0] - at_t), std::abs(s.a[0] - shifted)};
  };
  const auto [at_t_400, shifted_400] = errors(400);
  const auto [at_t_800, shifted_800] = errors(800);
  INFO("as u''(t): " << at_t_400 << " " << at_t_800 << "; shifted: " << shifted_400 << " "
                     << shifted_800);
  CHECK(std::log2(at_t_400 / at_t_800) == Approx(1.0).margin(0.1));
  CHECK(std::log2(shifted_400 / shifted_800) == Approx(2.0).margin(0.05));
  CHECK(shifted_800 < 0.1 * at_t_800);
  // ρ∞ = 1: α_m = α_f, the acceleration is second order at t_n itself.
  GeneralizedAlpha balanced(chung_hulbert_parameters(1.0));
  CHECK(test::observed_order(balanced) > 1.95);
}

TEST_CASE("generalized-alpha: a resumed integrator continues to the bit", "[time]") {
  CHECK(test::resumes_bit_identically(
      [] { return std::make_unique<GeneralizedAlpha>(chung_hulbert_parameters(0.8)); }, 2e-3,
      200, 73));
  CHECK(test::resumes_bit_identically(
      [] { return std::make_unique<GeneralizedAlpha>(chung_hulbert_parameters(0.0)); }, 2e-3,
      200, 1));
}
