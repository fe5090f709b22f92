#pragma once
/// \file
/// The recorder of a vehicle crossing (coupling/vehicle_bridge_system.hpp): the columns of
/// vehicle_crossing_probes() for the system's bridge and vehicles. It reads the system through
/// bridge(), traffic(), road(), n_bridge_dofs(), axle_position() and contact_force(), all const.

#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/recording/crossing_recorder.hpp"
#include "vbi/recording/deck_response.hpp"
#include "vbi/recording/sensor_layout.hpp"

namespace vbi {

class VehicleCrossingRecorder final : public CrossingRecorder {
 public:
  /// `system` must outlive the recorder; `sensors` (copied, not kept): the deck sensors beside
  /// the fixed columns and the columns recorded.
  explicit VehicleCrossingRecorder(const VehicleBridgeSystem& system,
                                   const SensorLayout& sensors = SensorLayout{});
  void write_row(const State& state, double* row) override;

 private:
  const VehicleBridgeSystem& system_;
  DeckResponse deck_;              ///< under-wheel and static columns (updated per row)
  std::vector<double> positions_;  ///< axle positions of the row being written [m]
  std::vector<double> loads_;      ///< contact forces of that row [N]
};

}  // namespace vbi
