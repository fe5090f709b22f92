#include "vbi/coupling/bridge_solver.hpp"

#include "vbi/core/error.hpp"
#include "vbi/coupling/band_bridge_solver.hpp"
#include "vbi/coupling/cholmod_bridge_solver.hpp"
#include "vbi/coupling/dense_inverse_bridge_solver.hpp"

namespace vbi {

void BridgeSolver::refactorize_for(const EffectiveCoefficients& c) {
  factorized_for_ = {-1.0, -1.0, -1.0};  // until the factorisation has succeeded
  refactorize(c);
  factorized_for_ = c;
  ++n_factorizations_;
}

std::unique_ptr<BridgeSolver> make_bridge_solver(const Bridge& bridge,
                                                 const BridgeSolverOptions& options) {
  using Factor = BridgeSolverOptions::Factor;
  // The beam's own bands (BeamStructure): M and K share its half-bandwidth.
  const bool band = options.factor == Factor::band ||
                    (options.factor == Factor::automatic &&
                     bridge.beam().mass_band().b() <= max_band_bandwidth);
  std::unique_ptr<BridgeSolver> solver;
  if (band)
    solver = std::make_unique<BandBridgeSolver>(bridge, options.sweep_kernel);
  else
    solver = std::make_unique<CholmodBridgeSolver>(bridge);
  if (bridge.n_dofs() <= options.dense_inverse_limit)
    solver = std::make_unique<DenseInverseBridgeSolver>(std::move(solver));
  return solver;
}

}  // namespace vbi
