// Wilson-θ (vbi/time/wilson_theta.hpp): parameter errors.
// (Dispersion and convergence order: validation/sdof_dispersion.)
#include "vbi/time/wilson_theta.hpp"

#include <catch2/catch.hpp>

#include "vbi/core/error.hpp"

using namespace vbi;

TEST_CASE("Wilson-theta: theta out of range is a clear error", "[time]") {
  // The key is range-checked where it is read; a call below the limit is a programmer error.
  CHECK_THROWS_AS(WilsonTheta(1.3), PreconditionError);
}
