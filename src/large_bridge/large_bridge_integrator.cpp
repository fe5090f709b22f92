#include "vbi/large_bridge/large_bridge_integrator.hpp"

#include "vbi/core/overloaded.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/large_bridge/fused_step_integrator.hpp"

namespace vbi {

std::unique_ptr<Integrator> make_large_bridge_integrator(const IntegratorOptions& options,
                                                         const SecondOrderSystem& system) {
  if (!FusedStepIntegrator::takes_fused_steps(system) ||
      static_cast<const VehicleBridgeSystem&>(system).n_bridge_dofs() < fused_step_min_dofs)
    return nullptr;
  return std::visit(
      Overloaded{[](const WilsonOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<FusedStepIntegrator>(o);
                 },
                 [](const NewmarkOptions& o) -> std::unique_ptr<Integrator> {
                   return std::make_unique<FusedStepIntegrator>(o);
                 },
                 // IDA and the α-family, Bathe and the central difference have no fused form: a
                 // crossing takes their own passes.
                 [](const auto&) -> std::unique_ptr<Integrator> { return nullptr; }},
      options);
}

}  // namespace vbi
