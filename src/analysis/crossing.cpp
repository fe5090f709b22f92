#include "vbi/analysis/crossing.hpp"

#include "vbi/core/error.hpp"
#include "vbi/time/time_loop.hpp"

namespace vbi {
namespace {

/// Records every output row into a preallocated table.
class HistoryRecorder final : public Observer {
 public:
  HistoryRecorder(const CrossingSystem& system, HistoryTable& table) : system_(system), table_(table) {}
  void observe(const State& state) override { system_.output_row(state, table_.append_row()); }

 private:
  const CrossingSystem& system_;
  HistoryTable& table_;
};

double vehicle_length(const Scenario& s) {
  if (s.model == "moving_force") return 0.0;
  return s.vehicle.axles.front().offset - s.vehicle.axles.back().offset;
}

}  // namespace

double crossing_end_time(const Scenario& s) {
  if (s.solver.end_time) return *s.solver.end_time;
  return (s.beam.total_length() + vehicle_length(s) - s.motion.start) / s.motion.speed;
}

std::pair<double, double> wheel_path(const Scenario& s, double end_time) {
  return {s.motion.start - vehicle_length(s), s.motion.start + s.motion.speed * end_time};
}

CrossingResult simulate_crossing(const Bridge& bridge, const Scenario& s, const RoadProfile& road) {
  validate(s.solver);
  CrossingResult result;
  std::unique_ptr<CrossingSystem> system;
  std::unique_ptr<Vehicle> vehicle;
  if (s.model == "moving_force") {
    MovingForce load = s.force;
    load.speed = s.motion.speed;
    load.start = s.motion.start;
    system = std::make_unique<MovingForceSystem>(bridge, load);
  } else {
    vehicle = std::make_unique<Vehicle>(s.vehicle);
    system = std::make_unique<VehicleBridgeSystem>(bridge, *vehicle, road, s.motion);
    result.static_axle_loads = vehicle->static_axle_loads();
  }
  result.end_time = crossing_end_time(s);
  const long n_steps = step_count(result.end_time, s.solver.dt);
  const bool needs_omega_max = s.solver.integrator == "newmark" && 2 * s.solver.newmark_beta < s.solver.newmark_gamma;
  std::unique_ptr<Integrator> integrator =
      make_integrator(s.solver, needs_omega_max ? system->highest_circular_frequency() : 0.0);

  result.history = HistoryTable(system->output_columns(), static_cast<std::size_t>(n_steps + 1));
  HistoryRecorder recorder(*system, result.history);
  State state;
  state.u = Vector::Zero(system->n_dofs());
  state.v = Vector::Zero(system->n_dofs());
  integrate(*system, *integrator, state, s.solver.dt, n_steps, recorder);

  result.n_steps = n_steps;
  result.n_factorizations = system->n_factorizations();
  if (auto* vbs = dynamic_cast<VehicleBridgeSystem*>(system.get()))
    result.n_vehicle_only_solves = vbs->n_vehicle_only_solves();
  result.integrator_statistics = integrator->statistics();
  return result;
}

CrossingResult simulate_crossing(const Scenario& s) {
  const Bridge bridge(s.beam, s.damping);
  const double end = crossing_end_time(s);
  const auto [x0, x1] = wheel_path(s, end);
  const auto road = make_road_profile(s.road, x0, x1);
  return simulate_crossing(bridge, s, *road);
}

}  // namespace vbi
