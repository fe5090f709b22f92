#pragma once
/// \file
/// The approach over one road, remembered for the crossings that repeat it.
///
/// A study drives the same vehicles at the same speed over the same road realisation once for
/// every condition level (the paired design: every level meets the same replicates, and a level
/// is usually a change of the bridge). While no axle is on the bridge the bridge does not act on
/// the vehicles, so those crossings' approaches are the same recurrence (ApproachPropagator) from
/// the same state under the same road forces. The memo runs it once and gives each later crossing
/// its end state and the states it handed its observer, in order, so that the later crossing's
/// observer sees exactly what it would have seen: the results are the same bits.

#include <cstddef>
#include <string>
#include <vector>

#include "vbi/coupling/approach_propagator.hpp"
#include "vbi/road/road_profile.hpp"

namespace vbi {

class ApproachMemo {
 public:
  /// A memo of approaches over `road` (which must outlive it) keeping the last `capacity` ones.
  explicit ApproachMemo(const RoadProfile& road, std::size_t capacity = 4);
  ApproachMemo(const ApproachMemo&) = delete;
  ApproachMemo& operator=(const ApproachMemo&) = delete;
  ~ApproachMemo();

  /// propagator.advance(state, n_steps, observe_from, bounds, observer, integrator_name), replayed
  /// from memory when an earlier call had the same recurrence (Φ, Γ, τ, Δt), the same wheels and
  /// vehicle motions, the same state and the same arguments. A call that throws is not kept.
  /// Throws PreconditionError if the propagator's vehicles drive another road than the memo's.
  void advance(const ApproachPropagator& propagator, State& state, long n_steps,
               double observe_from, const Vector& bounds, Observer& observer,
               const std::string& integrator_name);

  long n_replayed() const { return n_replayed_; }  ///< calls answered from memory
  long n_computed() const { return n_computed_; }  ///< calls that ran the recurrence

 private:
  struct Entry;
  const RoadProfile& road_;
  std::size_t capacity_;
  std::vector<Entry> entries_;  ///< oldest first
  long n_replayed_ = 0, n_computed_ = 0;
};

}  // namespace vbi
