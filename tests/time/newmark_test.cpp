// Newmark-β (vbi/time/newmark.hpp): parameter errors.
// (Dispersion and convergence order: validation/sdof_dispersion.)
#include "vbi/time/newmark.hpp"

#include <catch2/catch.hpp>

#include "vbi/core/error.hpp"

using namespace vbi;

TEST_CASE("Newmark: beta and gamma out of range are clear errors", "[time]") {
  // The keys are range-checked where they are read; a call outside the range is a programmer error.
  CHECK_THROWS_AS(Newmark(0.25, 0.4), PreconditionError);
  CHECK_THROWS_AS(Newmark(-0.1, 0.5), PreconditionError);
}
