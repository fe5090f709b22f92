// HHT-α (vbi/time/hht_alpha.hpp): its parameters as a generalized-α method, its order on the
// oscillator of docs/theory.md §4.4, resume to the bit. (Spectral radius, period elongation and
// amplitude decay against the closed form: validation/sdof_dispersion.)
#include "vbi/time/hht_alpha.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../support/integrator_checks.hpp"
#include "vbi/core/error.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/time/newmark.hpp"

using namespace vbi;

TEST_CASE("HHT-alpha: alpha_m = 0, alpha_f = -alpha, gamma = 1/2 - alpha, beta = (1 - alpha)^2/4",
          "[time]") {
  const AlphaParameters p = hht_parameters(-0.1);
  CHECK(p.alpha_m == 0.0);
  CHECK(p.alpha_f == 0.1);
  CHECK(p.gamma == Approx(0.6).epsilon(1e-15));
  CHECK(p.beta == Approx(0.3025).epsilon(1e-15));
  CHECK(hht_spectral_radius_at_infinity(-1.0 / 3.0) == Approx(0.5).epsilon(1e-15));
  CHECK_THROWS_AS(hht_parameters(-0.34), PreconditionError);
  CHECK_THROWS_AS(hht_parameters(0.01), PreconditionError);
  CHECK(make_integrator(HhtOptions{})->name() == "hht");
}

TEST_CASE("HHT-alpha: alpha = 0 is Newmark's average acceleration to rounding", "[time]") {
  test::DenseSystem system = test::forced_two_dof();
  GeneralizedAlpha hht(hht_parameters(0.0), "hht");
  Newmark newmark;
  State a, b;
  a.u = Vector::Constant(2, 0.01);
  a.v = Vector::Zero(2);
  b = a;
  hht.initialize(system, a);
  newmark.initialize(system, b);
  for (int i = 0; i < 300; ++i) {
    hht.step(system, 2e-3, a);
    newmark.step(system, 2e-3, b);
  }
  CHECK((a.u - b.u).norm() <= 1e-13 * b.u.norm());
  CHECK((a.v - b.v).norm() <= 1e-13 * b.v.norm());
}

TEST_CASE("HHT-alpha: second order in dt across its range", "[time]") {
  for (const double alpha : {-1.0 / 3.0, -0.1, -0.05}) {
    GeneralizedAlpha integrator(hht_parameters(alpha), "hht");
    INFO("alpha " << alpha);
    CHECK(test::observed_order(integrator) > 1.95);
    CHECK(test::observed_order(integrator) < 2.05);
  }
}

TEST_CASE("HHT-alpha: a resumed integrator continues to the bit", "[time]") {
  CHECK(test::resumes_bit_identically(
      [] { return std::make_unique<GeneralizedAlpha>(hht_parameters(-0.3), "hht"); }, 2e-3, 200,
      120));
}
