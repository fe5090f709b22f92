#include "vbi/analysis/run_estimate.hpp"

#include <cmath>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/recording/crossing_probes.hpp"

namespace vbi {

RunEstimate estimate_run(const Scenario& s) {
  RunEstimate e;
  const double n_spans = static_cast<double>(s.beam.span_lengths.size());
  const double n_elements = n_spans * static_cast<double>(s.beam.elements_per_span);
  e.n_bridge_dofs = 2.0 * (n_elements + 1.0) - (n_spans + 1.0);  // pinned at every support
  const double end = crossing_end_time(s);
  // A step longer than the whole run would take one step past its end (solver.dt = 1e3 went to
  // t = 1000 s while the run was to end at 1.025 s) or none at all (an end of 1e-12 s, a speed
  // of 1e308 m/s).
  if (!(s.solver.dt <= end)) {
    if (s.solver.end_time)
      throw SpecError("solver.end", format_number(*s.solver.end_time),
                      "ends the run before its first step of solver.dt = " +
                          format_number(s.solver.dt) + " s: give a later end or a shorter step");
    throw SpecError("solver.dt", format_number(s.solver.dt),
                    "is longer than the run, which ends at t = " + format_number(end) +
                        " s (the vehicle's exit): give a step <= that, or a slower vehicle");
  }
  e.n_steps = std::ceil(end / s.solver.dt);
  if (!(e.n_steps <= 1e12))
    throw SpecError(s.solver.end_time ? "solver.end" : "solver.dt",
                    format_number(s.solver.end_time ? *s.solver.end_time : s.solver.dt),
                    "the crossing to t = " + format_number(end) + " s would take " +
                        format_number(e.n_steps) + " steps; at most 1e12");
  // Each vehicle's columns (a further one's with its v<k>_x_front); a force adds only that.
  // The columns depend on the spans, supports and sensors, not on how finely the spans are
  // meshed: counted on a mesh of one element a span, so that the estimate of a bridge too large
  // to run is not paid by assembling it (10^7 elements took 14 s and 2.2 GB to be refused).
  BeamSpec coarse = s.beam;
  coarse.elements_per_span = 1;
  e.n_columns =
      vehicle_of(s) != nullptr
          ? static_cast<double>(
                vehicle_crossing_probes(BeamStructure(coarse), vehicle_specs(s), s.sensors).size())
          : 6.0 + (n_vehicles(s) - 1);
  e.bridge_bytes = 700.0 * e.n_bridge_dofs;
  e.history_bytes = 8.0 * (e.n_steps + 1.0) * e.n_columns;
  e.seconds = e.n_steps * (1e-6 + 25e-9 * e.n_bridge_dofs);
  return e;
}

}  // namespace vbi
