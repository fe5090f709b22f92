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
      {"generalized_alpha",
       "generalized-alpha (Chung & Hulbert), high-frequency damping set by solver.rho_inf",
       GeneralizedAlphaOptions{}},
      {"hht", "HHT-alpha (Hilber, Hughes & Taylor), alpha = solver.hht_alpha in [-1/3, 0]",
       HhtOptions{}},
      {"bathe",
       "Bathe's composite scheme (trapezoidal, then 3-point backward Euler; solver.bathe_gamma)",
       BatheOptions{}},
      {"central_difference", "explicit central difference, stable only for dt <= 2/omega_max",
       CentralDifferenceOptions{}},
  };
  return entries;
}

const std::string& integrator_name(const IntegratorOptions& options) {
  return integrator_registry()[options.index()].name;
}

IntegratorTraits integrator_traits(const IntegratorOptions& options) {
  return std::visit(
      Overloaded{[](const WilsonOptions& o) { return IntegratorTraits{true, o.theta, true, true}; },
                 [](const NewmarkOptions& o) {
                   return IntegratorTraits{true, 1.0, 2.0 * o.beta >= o.gamma, true};
                 },
                 [](const IdaOptions&) { return IntegratorTraits{false, 1.0, true, false}; },
                 [](const GeneralizedAlphaOptions& o) {
                   return IntegratorTraits{true, 1.0 - chung_hulbert_parameters(o.rho_inf).alpha_f,
                                           true, true};
                 },
                 [](const HhtOptions& o) {
                   return IntegratorTraits{true, 1.0 - hht_parameters(o.alpha).alpha_f, true, true};
                 },
                 // Two evaluations a step (t_n + γΔt, t_{n+1}): not one affine recurrence.
                 [](const BatheOptions&) { return IntegratorTraits{true, 1.0, true, false}; },
                 [](const CentralDifferenceOptions&) {
                   return IntegratorTraits{true, 1.0, false, true};
                 }},
      options);
}

double max_stable_step(const IntegratorOptions& options, double omega_max) {
  if (const auto* newmark = std::get_if<NewmarkOptions>(&options))
    return Newmark(newmark->beta, newmark->gamma).max_stable_step(omega_max);
  if (std::holds_alternative<CentralDifferenceOptions>(options))
    return CentralDifference::max_stable_step(omega_max);
  return std::numeric_limits<double>::infinity();
}

std::string stability_condition(const IntegratorOptions& options) {
  if (integrator_traits(options).unconditionally_stable) return "";
  if (std::holds_alternative<CentralDifferenceOptions>(options))
    return "is explicit: stable only for omega_max dt <= 2";
  return "with these parameters (2 beta < gamma) is stable only for omega_max dt <= "
         "1/sqrt(gamma/2 - beta)";
}

std::unique_ptr<Integrator> make_integrator(const IntegratorOptions& options) {
  return std::visit(
      Overloaded{[](const WilsonOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<WilsonTheta>(o.theta);
                 },
                 [](const NewmarkOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<Newmark>(o.beta, o.gamma);
                 },
                 [](const IdaOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<Ida>(o);
                 },
                 [](const GeneralizedAlphaOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<GeneralizedAlpha>(chung_hulbert_parameters(o.rho_inf),
                                                             "generalized_alpha");
                 },
                 [](const HhtOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<GeneralizedAlpha>(hht_parameters(o.alpha), "hht");
                 },
                 [](const BatheOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<BatheComposite>(o.gamma);
                 },
                 [](const CentralDifferenceOptions&) -> std::unique_ptr<Integrator> {
                   return std::make_unique<CentralDifference>();
                 }},
      options);
}

}  // namespace vbi
