#include "vbi/coupling/bridge_solver.hpp"

#include <algorithm>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/coupling/band_bridge_solver.hpp"
#include "vbi/coupling/cholmod_bridge_solver.hpp"
#include "vbi/coupling/dense_inverse_bridge_solver.hpp"

namespace vbi {

void BridgeSolver::refactorize_for(const EffectiveCoefficients& c) {
  if (kept_ == 2) {
    // The other factor: it holds c (a switch, no refactorisation), or it is the one used longer
    // ago and takes c.
    active_ = 1 - active_;
    if (c == factorized_for_[active_]) {
      active_for_ = c;
      factor_switched(c);
      return;
    }
  }
  factorized_for_[active_] = active_for_ = {-1.0, -1.0, -1.0};  // until it has succeeded
  refactorize(c);
  factorized_for_[active_] = active_for_ = c;
  ++n_factorizations_;
}

void BridgeSolver::keep_factorizations(int count) {
  if (count < 1 || count > 2)
    throw PreconditionError("BridgeSolver::keep_factorizations", std::to_string(count),
                            "keeps 1 or 2 factorisations");
  if (count == 2 && kept_ == 1) add_second_factor();
  kept_ = std::max(kept_, count);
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
