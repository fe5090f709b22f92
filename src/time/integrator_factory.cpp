#include "vbi/time/integrator_factory.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/time/newmark.hpp"
#include "vbi/time/wilson_theta.hpp"

namespace vbi {

void validate(const SolverSpec& spec) {
  if (spec.integrator != "wilson" && spec.integrator != "newmark" && spec.integrator != "ida")
    throw InputError("solver.integrator", spec.integrator, "must be wilson, newmark or ida");
  if (!(spec.dt > 0.0) || !std::isfinite(spec.dt))
    throw InputError("solver.dt", format_number(spec.dt), "must be > 0 [s]");
  if (spec.end_time && !(*spec.end_time > 0.0))
    throw InputError("solver.end", format_number(*spec.end_time),
                     "must be 'exit' or a time > 0 [s]");
  if (spec.integrator == "wilson") WilsonTheta{spec.theta};
  if (spec.integrator == "newmark") Newmark(spec.newmark_beta, spec.newmark_gamma);
  if (spec.integrator == "ida") validate(spec.ida);
}

std::unique_ptr<Integrator> make_integrator(const SolverSpec& spec, double omega_max) {
  validate(spec);
  if (spec.integrator == "wilson") return std::make_unique<WilsonTheta>(spec.theta);
  if (spec.integrator == "ida") return std::make_unique<Ida>(spec.ida);
  auto newmark = std::make_unique<Newmark>(spec.newmark_beta, spec.newmark_gamma);
  const double limit = newmark->max_stable_step(omega_max);
  if (spec.dt > limit)
    throw InputError("solver.dt", format_number(spec.dt),
                     "Newmark with beta = " + format_number(spec.newmark_beta) +
                         ", gamma = " + format_number(spec.newmark_gamma) +
                         " is only conditionally stable: for the highest mode (" +
                         format_number(omega_max / (2 * M_PI)) +
                         " Hz) dt must be <= " + format_number(limit) + " s");
  return newmark;
}

long step_count(double end_time, double dt) {
  return static_cast<long>(std::ceil(end_time / dt - 1e-9));
}

}  // namespace vbi
