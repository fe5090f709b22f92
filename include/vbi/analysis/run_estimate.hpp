#pragma once
/// \file
/// What a crossing will cost before anything is built: so that a run that cannot fit (10^7
/// elements, a step of 1e-7 s over a crossing) is refused up front with its estimate instead of
/// ending in bad_alloc after minutes.
///
/// Memory: ~700 B per bridge DOF (sparse M and K, the factor, the solve columns, measured at
/// 10^5–10^6 DOFs on the seed mesh) plus 8 B per history value. Time: ~1 µs per step plus 25 ns
/// per bridge DOF and step (the measured time loop on this project's 2-core machine kind, Release).
/// Estimates, not promises: within a factor of ~2.

#include "vbi/analysis/scenario.hpp"

namespace vbi {

struct RunEstimate {
  double n_bridge_dofs = 0;  ///< free DOFs of the mesh
  double n_steps = 0;        ///< time steps to the end
  double n_columns = 0;      ///< history columns
  double bridge_bytes = 0;   ///< [B]
  double history_bytes = 0;  ///< [B]
  double seconds = 0;        ///< [s]
  double bytes() const { return bridge_bytes + history_bytes; }
};

/// The estimate of one crossing of `scenario`. Throws SpecError(solver_end, or solver_dt when the
/// crossing ends at the exit) when the step count
/// passes 1e12 (it would not even be representable for solver.end = 1e308), and
/// SpecError(solver_dt) when one step is longer than the whole run.
RunEstimate estimate_run(const Scenario& scenario);

}  // namespace vbi
