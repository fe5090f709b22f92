#pragma once
/// \file
/// A second-order system that is a load or vehicle crossing the bridge: it also knows which
/// output columns it has (INTERFACE.md `history.csv`) and how long the crossing takes.

#include <string>
#include <vector>

#include "vbi/time/integrator.hpp"

namespace vbi {

class CrossingSystem : public SecondOrderSystem {
 public:
  /// history.csv columns after `t`, in INTERFACE.md order.
  virtual std::vector<std::string> output_columns() const = 0;
  /// Fills one row (output_columns().size() values) for `state`. Must not allocate.
  virtual void output_row(const State& state, double* row) const = 0;
  /// Time at which the last axle leaves the bridge [s] (`solver.end = exit`).
  virtual double exit_time() const = 0;
  /// Numeric factorisations of the bridge's effective matrix so far.
  virtual long n_factorizations() const = 0;
  /// Highest circular frequency of the coupled system's bridge part, for stability limits [rad/s].
  virtual double highest_circular_frequency() const = 0;
};

}  // namespace vbi
