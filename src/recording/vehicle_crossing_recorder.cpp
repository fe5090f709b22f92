#include "vbi/recording/vehicle_crossing_recorder.hpp"

#include "vbi/recording/crossing_probes.hpp"

namespace vbi {
namespace {

std::vector<const Vehicle*> members_of(const Traffic& traffic) {
  std::vector<const Vehicle*> vehicles;
  for (int k = 0; k < traffic.n_vehicles(); ++k) vehicles.push_back(&traffic.vehicle(k));
  return vehicles;
}

}  // namespace

VehicleCrossingRecorder::VehicleCrossingRecorder(const VehicleBridgeSystem& system,
                                                 const SensorLayout& sensors)
    : CrossingRecorder(
          vehicle_crossing_probes(system.bridge().beam(), members_of(system.traffic()), sensors)),
      system_(system),
      deck_(system.bridge().beam(), probes(), system.traffic().n_wheels()),
      positions_(static_cast<std::size_t>(system.traffic().n_wheels())),
      loads_(static_cast<std::size_t>(system.traffic().n_wheels())) {}

void VehicleCrossingRecorder::write_row(const State& s, double* row) {
  const Traffic& traffic = system_.traffic();
  if (deck_.active()) {
    for (int i = 0; i < traffic.n_wheels(); ++i) {
      positions_[i] = system_.axle_position(i, s.t);
      loads_[i] = deck_.needs_loads() ? system_.contact_force(i, s.t, s.u, s.v) : 0.0;
    }
    deck_.update(positions_.data(), traffic.static_wheel_loads().data(), loads_.data(),
                 traffic.n_wheels());
  }
  const Index n_bridge = system_.n_bridge_dofs();
  evaluate_probes(probes(), s, n_bridge, row, [&](const Probe& p) {
    switch (p.quantity) {
      case ProbeQuantity::front_position:  // vehicle 1's, or vehicle k's front wheel p.axle
        return p.axle > 0 ? system_.axle_position(p.axle, s.t) : traffic.motion(0).position(s.t);
      case ProbeQuantity::contact_force:
        return system_.contact_force(p.axle, s.t, s.u, s.v);
      case ProbeQuantity::road_elevation:
        return system_.road().elevation(system_.axle_position(p.axle, s.t));
      default:
        return deck_.value(p, s.u.head(n_bridge));
    }
  });
}

}  // namespace vbi
