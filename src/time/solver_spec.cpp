#include "vbi/time/solver_spec.hpp"

#include <cmath>

#include "vbi/core/error.hpp"

namespace vbi {

long step_count(double end_time, double dt) {
  const double n = std::ceil(end_time / dt - 1e-9);
  // A count past what a long holds is undefined behaviour to cast: refuse it (io/ checks the
  // keys against a far smaller limit first, analysis/run_estimate).
  if (!(n >= 0.0 && n < 9e18))
    throw PreconditionError("step_count",
                            format_number(end_time) + " s / " + format_number(dt) + " s",
                            "the step count must be a non-negative long");
  return static_cast<long>(n);
}

}  // namespace vbi
