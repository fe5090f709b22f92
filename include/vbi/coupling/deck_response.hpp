#pragma once
/// \file
/// The deck quantities a crossing system cannot read straight from its state: the response under
/// each wheel (the wheel moves, so its location is found each row) and the static response to the
/// loads standing where they are now, u_s = K⁻¹ f(t) with f = −Σ W_i N(x_i) (docs/theory.md §2.6).
/// K is factorised once when the static response is asked for; each row then costs one
/// back-substitution, allocation-free.

#include <memory>
#include <vector>

#include "vbi/coupling/probe.hpp"
#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {

class DeckResponse {
 public:
  /// `beam` must outlive this object. Factorises K only if `probes` need the static state.
  DeckResponse(const BeamStructure& beam, const std::vector<Probe>& probes);

  /// Before a row: the loads' positions [m] and static loads [N, downward] now. Solves for the
  /// static deck state if a probe needs it (a no-op otherwise).
  void update(const double* positions, const double* loads, int n_loads);

  /// The value of probe `p` (static_section or wheel_*) for the dynamic deck displacements `u`
  /// (the bridge's free DOFs first) and the loads' positions of the last update.
  double value(const Probe& p, ConstVectorRef u) const;

 private:
  const BeamStructure& beam_;
  bool static_needed_ = false;
  std::unique_ptr<CholmodFactor> stiffness_factor_;
  Vector load_, static_state_;  ///< f(t) and u_s(t) over the free DOFs
  std::vector<double> positions_;
};

}  // namespace vbi
