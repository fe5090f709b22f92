#include "vbi/recording/moving_force_recorder.hpp"

#include "vbi/recording/crossing_probes.hpp"

namespace vbi {

MovingForceRecorder::MovingForceRecorder(const MovingForceSystem& system,
                                         const SensorLayout& sensors)
    : CrossingRecorder(moving_force_probes(system.bridge().beam(),
                                           static_cast<int>(system.forces().size()), sensors)),
      system_(system),
      deck_(system.bridge().beam(), probes(), static_cast<int>(system.forces().size())),
      positions_(system.forces().size()) {}

void MovingForceRecorder::write_row(const State& state, double* row) {
  const std::vector<VehicleMotion>& motions = system_.motions();
  const std::vector<double>& forces = system_.forces();
  for (std::size_t k = 0; k < motions.size(); ++k) positions_[k] = motions[k].position(state.t);
  const int n = static_cast<int>(forces.size());
  deck_.update(positions_.data(), forces.data(), forces.data(), n);
  evaluate_probes(probes(), state, 0, row, [&](const Probe& p) {
    switch (p.quantity) {
      case ProbeQuantity::front_position:  // force 1's, or force p.axle's
        return positions_[p.axle > 0 ? p.axle : 0];
      case ProbeQuantity::contact_force:
        return forces[p.axle > 0 ? p.axle : 0];
      case ProbeQuantity::road_elevation:
        return 0.0;  // no road
      default:
        return deck_.value(p, state.u);
    }
  });
}

}  // namespace vbi
