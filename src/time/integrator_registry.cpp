#include "vbi/time/integrator_registry.hpp"

#include <limits>

#include "vbi/core/overloaded.hpp"

namespace vbi {

const std::vector<IntegratorEntry>& integrator_registry() {
  static const std::vector<IntegratorEntry> entries = {
      {"wilson", "Wilson-theta (theta >= 1.366, 1.420815 optimal), unconditionally stable",
       WilsonOptions{}},
      {"newmark", "Newmark-beta (beta = 1/4, gamma = 1/2: average acceleration)", NewmarkOptions{}},
      {"ida", "SUNDIALS IDA, variable-order BDF with error control (dt = output interval)",
       IdaOptions{}},
  };
  return entries;
}

const std::string& integrator_name(const IntegratorOptions& options) {
  return integrator_registry()[options.index()].name;
}

IntegratorTraits integrator_traits(const IntegratorOptions& options) {
  return std::visit(Overloaded{[](const WilsonOptions& o) {
                                 return IntegratorTraits{true, o.theta, true, true};
                               },
                               [](const NewmarkOptions& o) {
                                 return IntegratorTraits{true, 1.0, 2.0 * o.beta >= o.gamma, true};
                               },
                               [](const IdaOptions&) {
                                 return IntegratorTraits{false, 1.0, true, false};
                               }},
                    options);
}

double max_stable_step(const IntegratorOptions& options, double omega_max) {
  if (const auto* newmark = std::get_if<NewmarkOptions>(&options))
    return Newmark(newmark->beta, newmark->gamma).max_stable_step(omega_max);
  return std::numeric_limits<double>::infinity();
}

std::unique_ptr<Integrator> make_integrator(const IntegratorOptions& options) {
  return std::visit(Overloaded{[](const WilsonOptions& o) -> std::unique_ptr<Integrator> {
                                 return std::make_unique<WilsonTheta>(o.theta);
                               },
                               [](const NewmarkOptions& o) -> std::unique_ptr<Integrator> {
                                 return std::make_unique<Newmark>(o.beta, o.gamma);
                               },
                               [](const IdaOptions& o) -> std::unique_ptr<Integrator> {
                                 return std::make_unique<Ida>(o);
                               }},
                    options);
}

}  // namespace vbi
