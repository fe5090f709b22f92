// Integrator properties on the undamped SDOF u'' + ω² u = 0 against docs/theory.md §4.4 (computed
// there by amplification-matrix analysis): period elongation and amplitude decay at Δt/T = 0.1
// and 0.05 to 3 digits, spectral radius at Ω → ∞, and the observed order of convergence of u at
// t = 1.125 s (errors listed in §4.4, to 0.2 %).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "../../tests/support/dense_system.hpp"
#include "vbi/core/error.hpp"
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
