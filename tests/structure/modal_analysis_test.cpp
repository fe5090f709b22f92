// The sparse shift-invert Lanczos path agrees with the dense path and with the exact series.
#include "vbi/structure/modal_analysis.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/structure/beam_structure.hpp"

using namespace vbi;

TEST_CASE("sparse Lanczos (CHOLMOD shift-invert) on a large mesh", "[structure]") {
  // 300 elements = 600 DOFs: above the dense threshold. FE error of f_10 is ~1e-8 there; below
  // that, round-off in factorising the ill-conditioned K (cond ~ n^4) dominates: with 1000
  // elements f_1 is off by 2e-6, so finer meshes are no more accurate.
  BeamSpec spec;
  spec.elements_per_span = 300;
  const BeamStructure beam(spec);
  const std::vector<double> f = lowest_frequencies_hz(beam.stiffness(), beam.mass(), 10);
  const double c = std::sqrt(3.5e10 * 0.5273 / 28125.0);
  for (int n = 1; n <= 10; ++n) {
    const double exact = n * n * M_PI / (2 * 15.0 * 15.0) * c;
    CHECK(std::abs(f[n - 1] - exact) / exact < 1e-7);
  }
  CHECK_THROWS_AS(lowest_frequencies_hz(beam.stiffness(), beam.mass(), 0), std::invalid_argument);
}
