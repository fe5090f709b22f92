#include "run_limits.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi::app {
namespace {

std::string gib(double bytes) { return format_number(std::round(bytes / (1u << 30) * 100) / 100); }

}  // namespace

void check_run_fits(const CommandLine& cl, const Scenario& scenario, double bridge_copies,
                    double history_copies) {
  RunEstimate e;
  try {
    e = estimate_run(scenario);
  } catch (const SpecError& error) {
    throw with_key(error);
  }
  const double bridge = e.bridge_bytes * bridge_copies, history = e.history_bytes * history_copies;
  if (bridge + history <= cl.max_memory_bytes && e.seconds <= cl.max_seconds) return;
  const std::string what =
      "the run would need about " + gib(bridge + history) + " GiB (" +
      format_number(e.n_bridge_dofs) + " bridge DOFs: " + gib(bridge) + " GiB; " +
      format_number(e.n_steps) + " steps x " + format_number(e.n_columns) +
      " history columns: " + gib(history) + " GiB) and about " +
      format_number(std::round(e.seconds)) + " s; the limits are " + gib(cl.max_memory_bytes) +
      " GiB (--max-memory) and " + format_number(cl.max_seconds) + " s (--max-time)";
  // Blame what dominates: the mesh or the number of steps.
  if (bridge >= history)
    throw with_key(SpecError(ParameterId::bridge_elements_per_span,
                             std::to_string(scenario.beam.elements_per_span), what));
  throw with_key(SpecError(ParameterId::solver_dt, format_number(scenario.solver.dt), what));
}

}  // namespace vbi::app
