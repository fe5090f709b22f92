// Rayleigh damping: the two chosen modes get exactly ζ (docs/theory.md §2.3).
#include "vbi/structure/rayleigh_damping.hpp"

#include <catch2/catch.hpp>

#include "vbi/core/error.hpp"
#include "vbi/structure/bridge.hpp"

using namespace vbi;

TEST_CASE("Rayleigh coefficients of the seed bridge", "[structure]") {
  // Exact ω1, ω2 of docs/theory.md §2.3 and its tabulated α, β.
  const RayleighCoefficients c = rayleigh_coefficients(35.5332, 142.1327, 0.03, 0.03);
  CHECK(c.alpha == Approx(1.705592).epsilon(2e-6));
  CHECK(c.beta == Approx(3.377127e-4).epsilon(2e-6));
  CHECK(rayleigh_damping_ratio(c, 35.5332) == Approx(0.03).epsilon(1e-14));
  CHECK(rayleigh_damping_ratio(c, 142.1327) == Approx(0.03).epsilon(1e-14));
}

TEST_CASE("the bridge's modes i and j get exactly zeta, unequal ratios too", "[structure]") {
  const Bridge bridge(BeamSpec{}, RayleighSpec{0.05, 1, 3});
  const auto& w = bridge.circular_frequencies();
  CHECK(rayleigh_damping_ratio(bridge.rayleigh(), w[0]) == Approx(0.05).epsilon(1e-13));
  CHECK(rayleigh_damping_ratio(bridge.rayleigh(), w[2]) == Approx(0.05).epsilon(1e-13));
  const RayleighCoefficients c = rayleigh_coefficients(w[0], w[1], 0.01, 0.04);
  CHECK(rayleigh_damping_ratio(c, w[0]) == Approx(0.01).epsilon(1e-13));
  CHECK(rayleigh_damping_ratio(c, w[1]) == Approx(0.04).epsilon(1e-13));
  // C = αM + βK as a matrix.
  const Bridge b2 = bridge.with_damping_ratio(0.02);
  const SparseMatrix diff =
      b2.damping() - (b2.rayleigh().alpha * b2.mass() + b2.rayleigh().beta * b2.stiffness());
  CHECK(diff.norm() <= 1e-12 * b2.damping().norm());
}

TEST_CASE("bad damping input is a clear error", "[structure]") {
  // The ratio's range is checked where bridge.damping_ratio is read (tests/io/config_test.cpp).
  CHECK_THROWS_AS(validate(RayleighSpec{0.03, 2, 2}), SpecError);
  CHECK_THROWS_AS(Bridge(BeamSpec{}, RayleighSpec{0.03, 1, 99}), SpecError);
}
