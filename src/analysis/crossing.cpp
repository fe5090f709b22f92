#include "vbi/analysis/crossing.hpp"

#include <algorithm>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/coupling/vehicle_on_road_system.hpp"
#include "vbi/time/time_loop.hpp"

namespace vbi {
namespace {

/// Records every output row from `record_from` on into a preallocated table.
class HistoryRecorder final : public Observer {
 public:
  HistoryRecorder(const CrossingSystem& system, HistoryTable& table, double record_from)
      : system_(system), table_(table), record_from_(record_from) {}
  void observe(const State& state) override {
    if (state.t >= record_from_) system_.output_row(state, table_.append_row());
  }

 private:
  const CrossingSystem& system_;
  HistoryTable& table_;
  double record_from_;
};

/// On the approach only the vehicle is integrated: its state is embedded in a coupled state whose
/// bridge part is zero (as it is, exactly) and handed to the coupled system's recorder.
class ApproachRecorder final : public Observer {
 public:
  ApproachRecorder(const VehicleBridgeSystem& system, Observer& coupled_recorder)
      : coupled_recorder_(coupled_recorder) {
    full_.u = Vector::Zero(system.n_dofs());
    full_.v = Vector::Zero(system.n_dofs());
    full_.a = Vector::Zero(system.n_dofs());
  }
  void observe(const State& vehicle_state) override {
    embed(vehicle_state, full_);
    coupled_recorder_.observe(full_);
  }
  /// Copies the vehicle state into the tail of `full`, whose bridge part must be zero.
  static void embed(const State& vehicle_state, State& full) {
    full.t = vehicle_state.t;
    full.step = vehicle_state.step;
    full.u.tail(vehicle_state.u.size()) = vehicle_state.u;
    full.v.tail(vehicle_state.v.size()) = vehicle_state.v;
    full.a.tail(vehicle_state.a.size()) = vehicle_state.a;
  }

 private:
  Observer& coupled_recorder_;
  State full_;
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

CrossingResult simulate_crossing(const Bridge& bridge, const Scenario& s, const RoadProfile& road,
                                 double record_from) {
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
  const bool needs_omega_max =
      s.solver.integrator == "newmark" && 2 * s.solver.newmark_beta < s.solver.newmark_gamma;
  std::unique_ptr<Integrator> integrator =
      make_integrator(s.solver, needs_omega_max ? system->highest_circular_frequency() : 0.0);

  result.history = HistoryTable(system->output_columns(), static_cast<std::size_t>(n_steps + 1));
  // Rows from the first step at or after record_from (half a step of slack for round-off).
  const double record_time =
      record_from > 0 ? (std::ceil(record_from / s.solver.dt - 1e-9) - 0.5) * s.solver.dt : -1.0;
  HistoryRecorder recorder(*system, result.history, record_time);
  State state;
  state.u = Vector::Zero(system->n_dofs());
  state.v = Vector::Zero(system->n_dofs());
  state.a = Vector::Zero(system->n_dofs());

  // The approach: while every axle is before the bridge at every time the integrator evaluates
  // the system (t_n + θΔt for Wilson, t_{n+1} for Newmark), integrate the vehicle alone — the
  // coupled system's bridge rows are identically zero then. IDA keeps the coupled system (its
  // BDF history cannot be handed over without a restart).
  long n_approach = 0;
  auto* coupled = dynamic_cast<VehicleBridgeSystem*>(system.get());
  if (coupled != nullptr && s.solver.integrator != "ida") {
    const double lag = s.solver.integrator == "wilson" ? s.solver.theta : 1.0;
    const double t_enter = -s.motion.start / s.motion.speed;  // front axle at x = 0
    n_approach =
        std::clamp(static_cast<long>(std::floor(t_enter / s.solver.dt - lag)), 0L, n_steps);
  }
  if (n_approach > 0) {
    VehicleOnRoadSystem approach(*vehicle, road, s.motion);
    ApproachRecorder approach_recorder(*coupled, recorder);
    State vehicle_state;
    vehicle_state.u = Vector::Zero(approach.n_dofs());
    vehicle_state.v = Vector::Zero(approach.n_dofs());
    integrate(approach, *integrator, vehicle_state, s.solver.dt, n_approach, approach_recorder);
    ApproachRecorder::embed(vehicle_state, state);
    integrator->resume(*system, state);
    integrate_steps(*system, *integrator, state, s.solver.dt, n_steps - n_approach, recorder);
  } else {
    integrate(*system, *integrator, state, s.solver.dt, n_steps, recorder);
  }
  result.n_approach_steps = n_approach;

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
