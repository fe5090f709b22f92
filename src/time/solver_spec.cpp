#include "vbi/time/solver_spec.hpp"

#include <cmath>

namespace vbi {

long step_count(double end_time, double dt) {
  return static_cast<long>(std::ceil(end_time / dt - 1e-9));
}

}  // namespace vbi
