// Integrator properties on the undamped SDOF u'' + ω² u = 0 against docs/theory.md §4.4 (computed
// there by amplification-matrix analysis): period elongation and amplitude decay at Δt/T = 0.1
// and 0.05 to 3 digits, spectral radius at Ω → ∞, and the observed order of convergence of u at
// t = 1.125 s (errors listed in §4.4, to 0.2 %); and the α-family, Bathe's composite scheme and
// the central difference against their closed forms over Ω = 0.01 to 10 (at the end).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <functional>
#include <vector>

#include "../../tests/support/dense_system.hpp"
#include "common/integrator_closed_forms.hpp"
#include "vbi/core/error.hpp"
#include "vbi/time/bathe.hpp"
#include "vbi/time/central_difference.hpp"
#include "vbi/time/generalized_alpha.hpp"
#include "vbi/time/hht_alpha.hpp"
#include "vbi/time/ida.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"

using namespace vbi;

namespace {

using vbi::test::oscillator_error;

/// The one-step amplification matrix of [u, v, a] for u'' + ω² u = 0 (ω = 2π, T = 1 s), built
/// column by column from the integrator itself.
Eigen::Matrix3d amplification(Integrator& integrator, double dt) {
  test::DenseSystem sdof = test::oscillator(2 * M_PI);
  Eigen::Matrix3d a;
  for (int j = 0; j < 3; ++j) {
    State s;
    s.u = Vector::Zero(1);
    s.v = Vector::Zero(1);
    integrator.initialize(sdof, s);
    s.a = Vector::Zero(1);
    Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
    s.u[0] = e[0];
    s.v[0] = e[1];
    s.a[0] = e[2];
    integrator.step(sdof, dt, s);
    a.col(j) << s.u[0], s.v[0], s.a[0];
  }
  return a;
}

struct Dispersion {
  double period_elongation;  // T̄/T − 1
  double amplitude_decay;    // 1 − ρ^(T̄/Δt) per cycle
  double spectral_radius;
};

Dispersion dispersion(Integrator& integrator, double dt_over_t) {
  const Eigen::Matrix3d a = amplification(integrator, dt_over_t);
  const Eigen::EigenSolver<Eigen::Matrix3d> eig(a);
  std::complex<double> principal(0, 0);
  double radius = 0;
  for (int i = 0; i < 3; ++i) {
    const auto l = eig.eigenvalues()[i];
    radius = std::max(radius, std::abs(l));
    if (std::abs(l.imag()) > std::abs(principal.imag())) principal = l;
  }
  const double omega_bar = std::abs(std::arg(principal));  // per step
  const double omega = 2 * M_PI * dt_over_t;
  const double steps_per_cycle = 2 * M_PI / omega_bar;
  return {omega / omega_bar - 1, 1 - std::pow(std::abs(principal), steps_per_cycle), radius};
}

}  // namespace

TEST_CASE("Wilson theta = 1.420815: PE, AD at dt/T = 0.1 and spectral radius", "[validation]") {
  WilsonTheta wilson;
  const Dispersion d = dispersion(wilson, 0.1);
  CHECK(d.period_elongation == Approx(0.06424).epsilon(1e-3));
  CHECK(d.amplitude_decay == Approx(0.09009).epsilon(1e-3));
  const Dispersion d05 = dispersion(wilson, 0.05);
  CHECK(d05.period_elongation == Approx(0.01795).epsilon(2e-3));
  CHECK(d05.amplitude_decay == Approx(0.01569).epsilon(2e-3));
  CHECK(dispersion(wilson, 1e4).spectral_radius == Approx(0.520967).epsilon(1e-4));
}

TEST_CASE("Newmark average acceleration: PE 3.208 %, no decay, radius 1", "[validation]") {
  Newmark newmark;
  const Dispersion d = dispersion(newmark, 0.1);
  CHECK(d.period_elongation == Approx(0.03208).epsilon(1e-3));
  CHECK(std::abs(d.amplitude_decay) < 1e-12);
  CHECK(dispersion(newmark, 1e4).spectral_radius == Approx(1.0).epsilon(1e-12));
  Newmark linear(1.0 / 6.0, 0.5);
  CHECK(dispersion(linear, 0.1).period_elongation == Approx(0.01600).epsilon(2e-3));
  CHECK(linear.max_stable_step(1.0) == Approx(std::sqrt(12.0)));
}

TEST_CASE("observed order of convergence is 2 for Wilson and Newmark", "[validation]") {
  WilsonTheta wilson;
  Newmark newmark;
  const double w100 = oscillator_error(wilson, 100), w800 = oscillator_error(wilson, 800);
  const double n100 = oscillator_error(newmark, 100), n800 = oscillator_error(newmark, 800);
  CHECK(w100 == Approx(4.537e-3).epsilon(2e-3));  // docs/theory.md §4.4 errors
  CHECK(n100 == Approx(2.077e-3).epsilon(2e-3));
  CHECK(n800 == Approx(3.252e-5).epsilon(2e-3));
  CHECK(std::log2(w100 / w800) / 3 > 1.95);
  CHECK(std::log2(n100 / n800) / 3 > 1.95);
}

// The α-family, Bathe's composite scheme and the central difference: the spectral radius, period
// elongation and amplitude decay of each integrator's own amplification matrix (built by stepping
// it, above) against the closed forms of docs/theory.md §4.3, §4.9, §4.10
// (validation/common/integrator_closed_forms.hpp), at Ω = ωΔt = 0.01 · 10^(k/8), k = 0 .. 24
// (0.01 to 10). Tolerances: ρ within 1e-10; PE and AD within 1e-6 relative + 1e-10 (the
// eigenvalues of the stepped matrix carry ~1e-14, and PE, AD near Ω = 0.01 are 1e-5 and 1e-9).
// PE and AD are compared where the principal pair is complex in both.
namespace {

namespace ref = vbi::reference;

std::vector<double> omega_grid() {
  std::vector<double> grid;
  for (int k = 0; k <= 24; ++k) grid.push_back(0.01 * std::pow(10.0, k / 8.0));
  return grid;
}

/// The measured dispersion: the eigenvalues of the stepped amplification matrix at Ω.
ref::Dispersion measured(Integrator& integrator, double omega_dt) {
  const Eigen::Matrix3d a = amplification(integrator, omega_dt / (2 * M_PI));
  const Eigen::EigenSolver<Eigen::Matrix3d> eig(a);
  std::vector<std::complex<double>> roots;
  for (int i = 0; i < 3; ++i) roots.push_back(eig.eigenvalues()[i]);
  return ref::dispersion_from_roots(roots, omega_dt);
}

bool close(double x, double reference) {
  return std::abs(x - reference) <= 1e-6 * std::abs(reference) + 1e-10;
}

/// Every Ω of the grid: ρ, and PE and AD where both have a principal pair; returns how many Ω
/// had one (so that a case cannot pass by comparing nothing).
int check_against_closed_form(Integrator& integrator,
                              const std::function<ref::Dispersion(double)>& closed_form) {
  int compared = 0;
  for (const double omega_dt : omega_grid()) {
    const ref::Dispersion m = measured(integrator, omega_dt), c = closed_form(omega_dt);
    INFO(integrator.name() << " Omega " << omega_dt << ": rho " << m.spectral_radius << " vs "
                           << c.spectral_radius);
    CHECK(std::abs(m.spectral_radius - c.spectral_radius) <= 1e-10);
    CHECK(m.period_elongation.has_value() == c.period_elongation.has_value());
    if (m.period_elongation && c.period_elongation) {
      INFO("PE " << *m.period_elongation << " vs " << *c.period_elongation << ", AD "
                 << *m.amplitude_decay << " vs " << *c.amplitude_decay);
      CHECK(close(*m.period_elongation, *c.period_elongation));
      CHECK(close(*m.amplitude_decay, *c.amplitude_decay));
      ++compared;
    }
  }
  return compared;
}

}  // namespace

TEST_CASE("generalized-alpha: rho, PE and AD against the closed form, Omega 0.01 to 10",
          "[validation]") {
  for (const double rho : {0.0, 0.5, 0.8, 1.0}) {
    GeneralizedAlpha integrator(chung_hulbert_parameters(rho));
    const int compared = check_against_closed_form(
        integrator, [rho](double w) { return ref::generalized_alpha_dispersion(rho, w); });
    CHECK(compared >= 16);
    // ρ∞ itself: the roots tend to the triple −ρ∞ (at Ω = 1e6 still 1e-4 from it for ρ∞ = 0,
    // the cube root of 1/Ω²).
    CHECK(measured(integrator, 1e6).spectral_radius ==
          Approx(ref::generalized_alpha_dispersion(rho, 1e6).spectral_radius).margin(1e-9));
    CHECK(ref::generalized_alpha_dispersion(rho, 1e12).spectral_radius ==
          Approx(rho).margin(1e-6));
  }
  // The leading terms of docs/theory.md §4.3 at Ω = 0.01: PE ≈ c Ω², ξ̄ ≈ (1−ρ∞)³/(2(1+ρ∞)³) Ω³.
  const double rho = 0.8, w = 0.01;
  const ref::Dispersion d = ref::generalized_alpha_dispersion(rho, w);
  const double pe = (11 * std::pow(rho, 4) + 8 * std::pow(rho, 3) - 6 * rho * rho + 8 * rho + 11) /
                    (24 * std::pow(1 + rho, 4)) * w * w;
  const double xi = std::pow(1 - rho, 3) / (2 * std::pow(1 + rho, 3)) * std::pow(w, 3);
  CHECK(*d.period_elongation == Approx(pe).epsilon(1e-3));
  CHECK(*d.amplitude_decay == Approx(1 - std::exp(-2 * M_PI * xi)).epsilon(1e-3));
}

TEST_CASE("HHT-alpha: rho, PE and AD against the closed form, Omega 0.01 to 10", "[validation]") {
  for (const double alpha : {-1.0 / 3.0, -0.1, -0.05, 0.0}) {
    GeneralizedAlpha integrator(hht_parameters(alpha), "hht");
    const int compared = check_against_closed_form(
        integrator, [alpha](double w) { return ref::hht_dispersion(alpha, w); });
    CHECK(compared >= 16);
    CHECK(measured(integrator, 1e6).spectral_radius ==
          Approx((1 + alpha) / (1 - alpha)).margin(1e-4));
  }
  // docs/theory.md §4.4's table (HHT α = −0.1, Δt/T = 0.1): PE 3.951 %, AD 1.315 %.
  GeneralizedAlpha hht(hht_parameters(-0.1), "hht");
  const ref::Dispersion d = measured(hht, 0.2 * M_PI);
  CHECK(*d.period_elongation == Approx(0.03951).epsilon(1e-3));
  CHECK(*d.amplitude_decay == Approx(0.01315).epsilon(1e-3));
  const double w = 0.01, alpha = -0.1;  // leading terms: PE ≈ (1/12 − α/4 − 3α²/8) Ω²
  const ref::Dispersion small = ref::hht_dispersion(alpha, w);
  CHECK(*small.period_elongation == Approx((1.0 / 12 - alpha / 4 - 3 * alpha * alpha / 8) * w * w)
                                        .epsilon(1e-3));
  const double xi = -alpha * (1 + alpha) * (1 + alpha) / 8 * std::pow(w, 3);
  CHECK(*small.amplitude_decay == Approx(1 - std::exp(-2 * M_PI * xi)).epsilon(1e-3));
}

TEST_CASE("Bathe: rho, PE and AD against the closed form, Omega 0.01 to 10", "[validation]") {
  for (const double gamma : {0.5, 2.0 - std::sqrt(2.0), 0.3}) {
    BatheComposite integrator(gamma);
    const int compared = check_against_closed_form(
        integrator, [gamma](double w) { return ref::bathe_dispersion(gamma, w); });
    CHECK(compared >= 16);
    CHECK(measured(integrator, 1e6).spectral_radius < 1e-5);  // L-stable: ρ → 0
  }
  // γ = 1/2, leading terms: PE ≈ Ω²/24, ξ̄ ≈ Ω³/288.
  const double w = 0.01;
  const ref::Dispersion d = ref::bathe_dispersion(0.5, w);
  CHECK(*d.period_elongation == Approx(w * w / 24).epsilon(1e-3));
  CHECK(*d.amplitude_decay == Approx(1 - std::exp(-2 * M_PI * std::pow(w, 3) / 288)).epsilon(1e-3));
}

TEST_CASE("central difference: rho, PE and AD against the closed form, Omega 0.01 to 10",
          "[validation]") {
  CentralDifference integrator;
  const int compared = check_against_closed_form(
      integrator, [](double w) { return ref::central_difference_dispersion(w); });
  CHECK(compared >= 16);  // Ω < 2: the grid's first 17 points
  // Stable (ρ = 1, no decay) up to Ω = 2, unstable above: ρ = Ω²/2 − 1 + sqrt((Ω²/2 − 1)² − 1).
  CHECK(measured(integrator, 1.999).spectral_radius == Approx(1.0).margin(1e-9));
  const double w = 2.5, b = w * w / 2 - 1;
  CHECK(measured(integrator, w).spectral_radius == Approx(b + std::sqrt(b * b - 1)).epsilon(1e-12));
  // PE ≈ −Ω²/24 (the period shortens).
  CHECK(*ref::central_difference_dispersion(0.01).period_elongation ==
        Approx(-0.01 * 0.01 / 24).epsilon(1e-3));
}
