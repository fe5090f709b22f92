#include "vbi/recording/crossing_probes.hpp"

namespace vbi {

std::vector<Probe> vehicle_crossing_probes(const BeamStructure& beam, const VehicleSpec& vehicle,
                                           const SensorLayout& sensors) {
  return vehicle_crossing_probes(beam, std::vector<VehicleSpec>{vehicle}, sensors);
}

std::vector<Probe> vehicle_crossing_probes(const BeamStructure& beam,
                                           const std::vector<VehicleSpec>& vehicles,
                                           const SensorLayout& sensors) {
  std::vector<Vehicle> assembled;
  for (const VehicleSpec& spec : vehicles) assembled.emplace_back(spec);
  std::vector<const Vehicle*> pointers;
  for (const Vehicle& v : assembled) pointers.push_back(&v);
  return vehicle_crossing_probes(beam, pointers, sensors);
}

std::vector<Probe> vehicle_crossing_probes(const BeamStructure& beam,
                                           const std::vector<const Vehicle*>& vehicles,
                                           const SensorLayout& sensors) {
  std::vector<Probe> p = bridge_probes(beam);
  Index first_dof = 0;
  int first_wheel = 0;
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const std::size_t begin = p.size();
    const std::string prefix = k == 0 ? "" : "v" + std::to_string(k + 1) + "_";
    if (k > 0)  // where vehicle k is (vehicle 1's is the bridge probes' x_front)
      p.push_back({prefix + "x_front",
                   "m",
                   SignalWindow{},
                   ProbeQuantity::front_position,
                   -1,
                   first_wheel,
                   {}});
    append_vehicle_probes(p, *vehicles[k], sensors.all_vehicle_dofs, prefix, first_dof,
                          first_wheel);
    for (std::size_t q = begin; q < p.size(); ++q) p[q].vehicle = static_cast<int>(k);
    first_dof += vehicles[k]->n_dofs();
    first_wheel += vehicles[k]->n_axles();
  }
  const std::vector<Probe> deck = sensor_probes(beam, sensors, first_wheel);
  p.insert(p.end(), deck.begin(), deck.end());
  return keep_recorded(std::move(p), sensors);
}

void append_vehicle_probes(std::vector<Probe>& p, const Vehicle& vehicle, bool all_dofs,
                           const std::string& prefix, Index first_dof, int first_wheel) {
  const auto on_bridge = [first_wheel](int axle) {
    return SignalWindow{SignalWindow::Kind::axle_on_bridge, first_wheel + axle};
  };
  // Each coordinate's columns: a unit row is the DOF itself, otherwise (a coordinate a hinge
  // eliminated) its combination of the vehicle's DOFs, which start at first_dof.
  const auto add = [&](const VehicleCoordinate& c, const char* suffix, int rate) {
    Probe probe;
    probe.name = prefix + c.name + suffix;
    probe.unit = std::string(c.rotation ? "rad" : "m") + (rate == 0   ? ""
                                                          : rate == 1 ? "/s"
                                                                      : "/s^2");
    probe.window = c.axle >= 0 ? on_bridge(c.axle) : SignalWindow{};
    probe.axle = c.axle >= 0 ? first_wheel + c.axle : -1;
    probe.rate = rate;
    if (c.dof >= 0) {
      probe.quantity = rate == 0   ? ProbeQuantity::dof_displacement
                       : rate == 1 ? ProbeQuantity::dof_velocity
                                   : ProbeQuantity::dof_acceleration;
      probe.dof = first_dof + c.dof;
    } else {
      probe.quantity = ProbeQuantity::vehicle_coordinate;
      probe.dof = first_dof;
      probe.combination = c.row;
    }
    p.push_back(std::move(probe));
  };
  for (const VehicleCoordinate& c : vehicle.coordinates()) {
    if (all_dofs) {
      add(c, "_disp", 0);
      add(c, "_vel", 1);
      add(c, "_acc", 2);
    } else {
      // The standard columns: bounce and axle displacement and acceleration, pitch acceleration.
      if (!c.rotation) add(c, "_disp", 0);
      add(c, "_acc", 2);
    }
  }
  const int n = vehicle.n_axles();
  for (int i = 0; i < n; ++i)
    p.push_back({prefix + "contact" + std::to_string(i + 1) + "_force",
                 "N",
                 on_bridge(i),
                 ProbeQuantity::contact_force,
                 -1,
                 first_wheel + i,
                 {}});
  for (int i = 0; i < n; ++i)
    p.push_back({prefix + "road" + std::to_string(i + 1),
                 "m",
                 on_bridge(i),
                 ProbeQuantity::road_elevation,
                 -1,
                 first_wheel + i,
                 {}});
}

std::vector<Probe> moving_force_probes(const BeamStructure& beam, int n_forces,
                                       const SensorLayout& sensors) {
  std::vector<Probe> probes = bridge_probes(beam);
  for (int k = 1; k < n_forces; ++k) {
    probes.push_back({"v" + std::to_string(k + 1) + "_x_front",
                      "m",
                      SignalWindow{},
                      ProbeQuantity::front_position,
                      -1,
                      k,
                      {}});
    probes.back().vehicle = k;
  }
  const std::vector<Probe> deck = sensor_probes(beam, sensors, n_forces);
  probes.insert(probes.end(), deck.begin(), deck.end());
  return keep_recorded(std::move(probes), sensors);
}

}  // namespace vbi
