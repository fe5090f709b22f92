// The solver keys (solver_keys.hpp) and the SolverSpec they make.
#include "vbi/time/solver_keys.hpp"

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/time/wilson_theta.hpp"

namespace vbi {

namespace {

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const IntegratorEntry& e : integrator_registry()) names.push_back(e.name);
  return names;
}

}  // namespace

void declare_solver_keys(ParameterList& l, SolverKeys& solver) {
  std::string help;
  for (const IntegratorEntry& e : integrator_registry())
    help += (help.empty() ? "" : "; ") + e.name + ": " + e.description;
  l.add_choice("solver.integrator", solver.integrator, help, integrator_names());
  l.add("solver.dt", solver.dt, "s", "time step (for ida: output interval)", Range::positive());
  l.add("solver.theta", solver.wilson.theta, "",
        "Wilson theta (>= (1+sqrt(3))/2 for unconditional stability; 1.420815 is optimal)",
        Range{WilsonTheta::stability_limit(), WilsonTheta::largest_theta()});
  l.add("solver.newmark_beta", solver.newmark.beta, "", "Newmark beta", {0.0, 1.0});
  l.add("solver.newmark_gamma", solver.newmark.gamma, "", "Newmark gamma (gamma < 1/2 is unstable)",
        {0.5, 1.0});
  l.add("solver.rho_inf", solver.generalized_alpha.rho_inf, "",
        "generalized-alpha spectral radius at infinite frequency (1: no damping; 0: the most)",
        {0.0, 1.0});
  l.add("solver.hht_alpha", solver.hht.alpha, "",
        "HHT alpha (0: average acceleration; -1/3: the most high-frequency damping)",
        {-1.0 / 3.0, 0.0});
  l.add("solver.bathe_gamma", solver.bathe.gamma, "",
        "Bathe's composite scheme: the trapezoidal sub-step's fraction of dt",
        {0.0, 1.0, true, true});
  l.add("solver.rtol", solver.ida.rtol, "", "IDA relative tolerance", Range::positive());
  l.add("solver.atol", solver.ida.atol, "m, m/s", "IDA absolute tolerance", Range::positive());
  l.add("solver.max_order", solver.ida.max_order, "", "IDA maximum BDF order", {1.0, 5.0});
  l.declare(
      {"solver.end", "s", "", "exit | a time > 0",
       "exit = when the rear axle leaves the bridge, or an end time"},
      [&solver](const std::string& text) {
        const std::string t = trim(text);
        if (t == "exit") {
          solver.end_time.reset();
          return;
        }
        double v = 0.0;
        try {
          v = parse_number("solver.end", t);
        } catch (const InputError&) {
          throw InputError("solver.end", text, "must be 'exit' or a time > 0 [s]");
        }
        if (!(v > 0.0)) throw InputError("solver.end", text, "must be 'exit' or a time > 0 [s]");
        solver.end_time = v;
      },
      [&solver] { return solver.end_time ? format_number(*solver.end_time) : std::string("exit"); },
      {[&solver](double t) {
         if (!(t > 0.0))
           throw InputError("solver.end", format_number(t), "must be 'exit' or a time > 0 [s]");
         solver.end_time = t;
       },
       [&solver] { return solver.end_time; }});
}

SolverSpec to_solver_spec(const SolverKeys& solver) {
  SolverSpec spec;
  if (solver.integrator == "newmark")
    spec.integrator = solver.newmark;
  else if (solver.integrator == "ida")
    spec.integrator = solver.ida;
  else if (solver.integrator == "generalized_alpha")
    spec.integrator = solver.generalized_alpha;
  else if (solver.integrator == "hht")
    spec.integrator = solver.hht;
  else if (solver.integrator == "bathe")
    spec.integrator = solver.bathe;
  else if (solver.integrator == "central_difference")
    spec.integrator = CentralDifferenceOptions{};
  else
    spec.integrator = solver.wilson;
  spec.dt = solver.dt;
  spec.end_time = solver.end_time;
  return spec;
}

}  // namespace vbi
