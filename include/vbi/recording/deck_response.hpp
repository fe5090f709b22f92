#pragma once
/// \file
/// The deck quantities a crossing system cannot read straight from its state: section forces
/// with the part of the wheel loads inside the sensor's element, the response under each wheel
/// (the wheel moves, so its location is found each row), and the static response to the loads
/// standing where they are now, u_s = K⁻¹ f(t) with f = −Σ W_i N(x_i) (docs/theory.md §2.6).
/// K is factorised once when the static response is asked for; each row then costs one
/// back-substitution, allocation-free.

#include <memory>
#include <vector>

#include "vbi/linalg/cholmod_factor.hpp"
#include "vbi/recording/probe.hpp"
#include "vbi/structure/beam_structure.hpp"

namespace vbi {

class DeckResponse {
 public:
  /// `beam` must outlive this object; `n_loads` wheels (or forces) at most. Factorises K only if
  /// `probes` need the static state.
  DeckResponse(const BeamStructure& beam, const std::vector<Probe>& probes, int n_loads);

  /// Before a row: each load's position [m], its static value W_i and its value now P_i (the
  /// contact force) [N, downward]. Solves for the static deck state if a probe needs it.
  void update(const double* positions, const double* static_loads, const double* loads,
              int n_loads);
  /// Whether a probe needs the loads' current values (else `loads` may be the static ones).
  bool needs_loads() const { return needs_loads_; }
  /// Whether any probe is this object's (else update() is a no-op: the seed's columns cost
  /// nothing extra).
  bool active() const { return active_; }

  /// The value of probe `p` (section_force, static_section or wheel_*) for the dynamic deck
  /// displacements `u` (the bridge's free DOFs) and the loads of the last update.
  double value(const Probe& p, ConstVectorRef u) const;

 private:
  /// Σ over the loads inside `point`'s element of the clamped-element moment (or shear).
  double load_part(const SectionPoint& point, bool shear, const double* loads) const;

  const BeamStructure& beam_;
  bool static_needed_ = false, needs_loads_ = false, active_ = false;
  std::unique_ptr<CholmodFactor> stiffness_factor_;
  Vector load_, static_state_;  ///< f(t) and u_s(t) over the free DOFs
  std::vector<double> positions_, static_loads_, loads_;
  std::vector<SectionPoint> load_points_;  ///< where each load is (element -1: off the deck)
};

}  // namespace vbi
