#include "vbi/analysis/growth_guard.hpp"

#include <cmath>

#include "../linalg/double_pair.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

/// Whether |u_i| > bound_i for some i: the comparisons of (|u| > bounds).any(), two a step in one
/// SSE2 register and without an exit per entry (a NaN compares false, as there; the finiteness
/// check reports it).
bool any_exceeds(const double* u, const double* bound, Index n) {
  MaskPair any = {0, 0};
  Index i = 0;
  for (; i + 2 <= n; i += 2) {
    const DoublePair x = load_pair(u + i);
    const DoublePair magnitude = {std::abs(x[0]), std::abs(x[1])};
    any |= magnitude > load_pair(bound + i);
  }
  bool exceeds = any[0] != 0 || any[1] != 0;
  for (; i < n; ++i) exceeds = exceeds || std::abs(u[i]) > bound[i];
  return exceeds;
}

}  // namespace

void GrowthGuard::observe(const State& state) {
  if (any_exceeds(state.u.data(), bounds_.data(), state.u.size())) {
    Index worst = 0;
    (state.u.array().abs() / bounds_.array()).maxCoeff(&worst);
    throw NumericalError(
        "the state grew past any physical response: " + system_.describe_dof(worst) + " = " +
            format_number(state.u[worst]) + " exceeds " + format_number(bounds_[worst]) +
            " (1000 times the static or road scale): the step is unstable for this system "
            "(reduce the time step or use an unconditionally stable integrator)",
        state.step, state.t);
  }
  next_.observe(state);
}

}  // namespace vbi
