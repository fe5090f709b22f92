#pragma once
/// \file
/// The recorder of moving forces (coupling/moving_force_system.hpp): the columns of
/// moving_force_probes(). It reads the system through bridge(), motions() and forces(), all
/// const; a force's contact force is the force itself, its road 0.

#include "vbi/coupling/moving_force_system.hpp"
#include "vbi/recording/crossing_recorder.hpp"
#include "vbi/recording/deck_response.hpp"
#include "vbi/recording/sensor_layout.hpp"

namespace vbi {

class MovingForceRecorder final : public CrossingRecorder {
 public:
  /// `system` must outlive the recorder; `sensors` (copied, not kept): the deck sensors beside
  /// the fixed columns and the columns recorded.
  explicit MovingForceRecorder(const MovingForceSystem& system,
                               const SensorLayout& sensors = SensorLayout{});
  void write_row(const State& state, double* row) override;

 private:
  const MovingForceSystem& system_;
  DeckResponse deck_;              ///< sensor columns needing the loads' positions or static state
  std::vector<double> positions_;  ///< of the row being written [m]
};

}  // namespace vbi
