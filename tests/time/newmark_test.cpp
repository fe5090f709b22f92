// Newmark-β (vbi/time/newmark.hpp): parameter errors.
// (Dispersion and convergence order: validation/sdof_dispersion.)
#include "vbi/time/newmark.hpp"

#include <catch2/catch.hpp>

using namespace vbi;

TEST_CASE("Newmark: beta and gamma out of range are clear errors", "[time]") {
  CHECK_THROWS_WITH(Newmark(0.25, 0.4), Catch::StartsWith("solver.newmark_gamma"));
  CHECK_THROWS_WITH(Newmark(-0.1, 0.5), Catch::StartsWith("solver.newmark_beta"));
}
