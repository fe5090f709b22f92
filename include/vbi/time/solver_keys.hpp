#pragma once
/// \file
/// The solver keys (solver.*: docs/interface.md), declared beside the values they set, and the
/// SolverSpec they make. Every integrator's options are kept, whichever is chosen, so that a key
/// of one may be given before solver.integrator names it.

#include <optional>
#include <string>

#include "vbi/core/parameter_list.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/time/solver_spec.hpp"

namespace vbi {

struct SolverKeys {
  std::string integrator = integrator_name(SolverSpec{}.integrator);  ///< a registry name
  WilsonOptions wilson;
  NewmarkOptions newmark;
  IdaOptions ida;
  GeneralizedAlphaOptions generalized_alpha;
  HhtOptions hht;
  BatheOptions bathe;
  double dt = SolverSpec{}.dt;     ///< [s]
  std::optional<double> end_time;  ///< solver.end [s]; unset = exit (the last axle leaves)
};

/// Binds the solver keys to `solver`.
void declare_solver_keys(ParameterList& list, SolverKeys& solver);

/// The solver of `solver`: the chosen integrator's options, the step and the end.
SolverSpec to_solver_spec(const SolverKeys& solver);

}  // namespace vbi
