#pragma once
/// \file
/// What a crossing records: its history columns (probes) and, for each state of its system, one
/// row of their values. The systems of coupling/ do the physics and their algebra; a recorder
/// reads a system through its const accessors (positions, contact forces, the road) and keeps
/// the workspace of a row (the deck response's loads and static state) itself. Rows allocate
/// nothing.

#include <utility>
#include <vector>

#include "vbi/recording/probe.hpp"
#include "vbi/time/integrator.hpp"

namespace vbi {

class CrossingRecorder {
 public:
  virtual ~CrossingRecorder() = default;
  /// What one row holds, in column order (the first probe is t).
  const std::vector<Probe>& probes() const { return probes_; }
  /// Fills one row (probes().size() values) for `state` of the recorded system. Must not
  /// allocate.
  virtual void write_row(const State& state, double* row) = 0;

 protected:
  explicit CrossingRecorder(std::vector<Probe> probes) : probes_(std::move(probes)) {}

 private:
  std::vector<Probe> probes_;
};

}  // namespace vbi
