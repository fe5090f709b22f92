// Wilson-θ (vbi/time/wilson_theta.hpp): parameter errors.
// (Dispersion and convergence order: validation/sdof_dispersion.)
#include "vbi/time/wilson_theta.hpp"

#include <catch2/catch.hpp>

using namespace vbi;

TEST_CASE("Wilson-theta: theta out of range is a clear error", "[time]") {
  CHECK_THROWS_WITH(WilsonTheta(1.3), Catch::StartsWith("solver.theta"));
}
