// The central difference (vbi/time/central_difference.hpp): its stability limit, that it is
// Newmark β = 0, γ = 1/2, its order on the oscillator of docs/theory.md §4.4, resume to the bit.
// (The crossing's refusal of a step above the limit: tests/analysis/crossing_test.cpp; spectral
// radius and period error against the closed form: validation/sdof_dispersion.)
#include "vbi/time/central_difference.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../support/integrator_checks.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/time/newmark.hpp"

using namespace vbi;

TEST_CASE("central difference: stable for dt <= 2/omega_max, refused by the registry above",
          "[time]") {
  CHECK(CentralDifference::max_stable_step(100.0) == 0.02);
  const IntegratorOptions options = CentralDifferenceOptions{};
  CHECK_FALSE(integrator_traits(options).unconditionally_stable);
  CHECK(max_stable_step(options, 4e4) == 5e-5);
  // Just below the limit the oscillator stays bounded; just above it grows without bound.
  for (const double ratio : {0.999, 1.001}) {
    test::DenseSystem sdof = test::oscillator(100.0);
    CentralDifference integrator;
    State s;
    s.u = Vector::Constant(1, 1.0);
    s.v = Vector::Zero(1);
    integrator.initialize(sdof, s);
    const double dt = ratio * CentralDifference::max_stable_step(100.0);
    double peak = 0.0;
    for (int i = 0; i < 20000 && peak <= 1e6; ++i) {
      integrator.step(sdof, dt, s);
      peak = std::max(peak, std::abs(s.u[0]));
    }
    INFO("dt / limit " << ratio << ": max |u| " << peak);
    if (ratio < 1.0)
      CHECK(peak < 30.0);  // 1/sqrt(1 − (Ω/2)²) ≈ 22 at Ω/2 = 0.999
    else
      CHECK(peak > 1e6);
  }
}

TEST_CASE("central difference: Newmark beta = 0, gamma = 1/2 to rounding", "[time]") {
  test::DenseSystem system = test::forced_two_dof();
  CentralDifference central;
  Newmark newmark(0.0, 0.5);
  State a, b;
  a.u = Vector::Constant(2, 0.01);
  a.v = Vector::Zero(2);
  b = a;
  central.initialize(system, a);
  newmark.initialize(system, b);
  for (int i = 0; i < 300; ++i) {
    central.step(system, 2e-3, a);
    newmark.step(system, 2e-3, b);
  }
  CHECK((a.u - b.u).norm() <= 1e-13 * b.u.norm());
  CHECK((a.v - b.v).norm() <= 1e-13 * b.v.norm());
}

TEST_CASE("central difference: second order in dt", "[time]") {
  CentralDifference integrator;
  CHECK(test::observed_order(integrator) > 1.95);
  CHECK(test::observed_order(integrator) < 2.05);
}

TEST_CASE("central difference: a resumed integrator continues to the bit", "[time]") {
  CHECK(test::resumes_bit_identically([] { return std::make_unique<CentralDifference>(); }, 2e-3,
                                      200, 50));
}
