#include "vbi/analysis/crossing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "vbi/analysis/approach.hpp"
#include "vbi/analysis/contact_accuracy.hpp"
#include "vbi/analysis/growth_guard.hpp"
#include "vbi/analysis/static_start.hpp"
#include "vbi/core/error.hpp"
#include "vbi/recording/moving_force_recorder.hpp"
#include "vbi/recording/vehicle_crossing_recorder.hpp"
#include "vbi/time/integrator_registry.hpp"
#ifdef VBI_LARGE_BRIDGE
#include "vbi/large_bridge/large_bridge_integrator.hpp"
#endif
#include "vbi/time/time_loop.hpp"

namespace vbi {
namespace {

/// Records every output row from `record_from` on into a preallocated table.
class HistoryRecorder final : public Observer {
 public:
  HistoryRecorder(CrossingRecorder& rows, HistoryTable& table, double record_from)
      : rows_(rows), table_(table), record_from_(record_from) {}
  void observe(const State& state) override {
    if (state.t >= record_from_) rows_.write_row(state, table_.append_row());
  }

 private:
  CrossingRecorder& rows_;
  HistoryTable& table_;
  double record_from_;
};

/// On the approach only the vehicle is integrated: its state is embedded in a coupled state whose
/// bridge part is zero (as it is, exactly) and handed to the coupled system's recorder.
class ApproachRecorder final : public Observer {
 public:
  ApproachRecorder(const CrossingSystem& system, Observer& coupled_recorder)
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

/// The start of every vehicle the crossing can begin from (SpecError naming vehicle.start, or
/// traffic.* for a further vehicle, otherwise).
void check_start(const Scenario& s) {
  const double L = s.beam.total_length();
  for (int k = 0; k < n_vehicles(s); ++k) {
    const VehicleMotion& m = motion_of(s, k);
    const Load& load = load_of(s, k);
    const double length = load_length(load);
    const std::string label = member_label(k);
    if (load.index() != s.load.index())
      throw SpecError("traffic.models",
                      label + (vehicle_of(s) ? "moving_force" : "a vehicle"),
                      "all vehicles or all moving forces: not a mix (vehicle 1 is " +
                          std::string(vehicle_of(s) ? "a vehicle" : "moving_force") + ")");
    if (!std::isfinite(m.start))
      throw SpecError(start_parameter(k), label + format_number(m.start), "must be finite [m]");
    if (!(m.start_time >= 0.0) || !std::isfinite(m.start_time))
      throw SpecError("traffic.start_times", label + format_number(m.start_time),
                      "must be finite and >= 0 [s]");
    const bool forward = m.direction == Direction::forward;
    if (std::holds_alternative<MovingForceLoad>(load) && (forward ? m.start > 0.0 : m.start < L))
      throw SpecError(start_parameter(k), label + format_number(m.start),
                      forward ? "a moving force starts off the bridge, at <= 0 [m] (it starts the "
                                "bridge at rest, undeformed)"
                              : "a moving force driving backward starts off the bridge, at >= " +
                                    format_number(L) +
                                    " [m] (it starts the bridge at rest, undeformed)");
    if (forward && !(m.start < L + length))
      throw SpecError(start_parameter(k), label + format_number(m.start),
                      "the last axle must still be on or before the bridge at t = 0: < " +
                          format_number(L + length) + " [m]");
    if (!forward && !(m.start > -length))
      throw SpecError(start_parameter(k), label + format_number(m.start),
                      "driving backward, the last axle must still be on or before the bridge "
                      "(coming from the right) at t = 0: > " +
                          format_number(-length) + " [m]");
  }
}

}  // namespace

double crossing_end_time(const Scenario& s) {
  check_start(s);
  // The exit: the first time the last axle of the last vehicle has left the deck (forward: the
  // front axle a vehicle length past L; backward: a vehicle length before 0).
  const double L = s.beam.total_length();
  double exit = 0.0;
  for (int k = 0; k < n_vehicles(s); ++k) {
    const VehicleMotion& m = motion_of(s, k);
    const double length = load_length(load_of(s, k));
    const double exit_k = member_exit_time(m, length, L);
    if (!std::isfinite(exit_k)) {
      const double front_at = m.direction == Direction::forward ? L + length : -length;
      throw SpecError(acceleration_parameter(k), member_label(k) + format_number(m.acceleration),
                      "the vehicle stops after " +
                          format_number(m.speed * (m.stop_time() - m.start_time) / 2) +
                          " m, before its last axle leaves the bridge (front axle at " +
                          format_number(front_at) +
                          " m): a braking vehicle must leave the bridge before it stops [m/s^2]");
    }
    exit = std::max(exit, exit_k);
  }
  if (s.solver.end_time) return *s.solver.end_time;
  return exit;
}

double record_start_time(double record_from, double dt) {
  return record_from > 0 ? (std::ceil(record_from / dt - 1e-9) - 0.5) * dt : -1.0;
}

double first_entry_time(const Scenario& s) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n_vehicles(s); ++k)
    t = std::min(
        t, member_entry_time(motion_of(s, k), load_length(load_of(s, k)), s.beam.total_length()));
  return t;
}

std::pair<double, double> wheel_path(const Scenario& s, double end_time) {
  // The last step starts at t_{N-1} and evaluates the system up to evaluation_lead steps later
  // (Wilson: t_{N-1} + θΔt, beyond t_N): the road must reach the front axle there.
  const long n_steps = step_count(end_time, s.solver.dt);
  const double lead = integrator_traits(s.solver.integrator).evaluation_lead;
  const double t_last = std::max(end_time, (static_cast<double>(n_steps - 1) + lead) * s.solver.dt);
  double first = 0.0, last = 0.0;
  for (int k = 0; k < n_vehicles(s); ++k) {
    const VehicleMotion& m = motion_of(s, k);
    if (!(t_last < m.stop_time()))
      throw SpecError(acceleration_parameter(k), member_label(k) + format_number(m.acceleration),
                      "the braking vehicle stops at t = " + format_number(m.stop_time()) +
                          " s, before the run's last step (t = " + format_number(t_last) +
                          " s): the run must end while it still moves (solver.end) [m/s^2]");
    const double length = load_length(load_of(s, k));
    // Forward the last axle trails at smaller x, backward at larger x.
    const std::pair<double, double> path =
        m.direction == Direction::forward
            ? std::pair<double, double>{m.start - length, m.position(t_last)}
            : std::pair<double, double>{m.position(t_last), m.start + length};
    first = k == 0 ? path.first : std::min(first, path.first);
    last = k == 0 ? path.second : std::max(last, path.second);
  }
  return {first, last};
}

namespace {

/// The integrator for `s`, its step checked against the stability limit of `system`: on a large
/// bridge the fused step's (large_bridge/, where the build has it), else the registry's.
std::unique_ptr<Integrator> checked_integrator(const Scenario& s, const CrossingSystem& system) {
  const IntegratorOptions& options = s.solver.integrator;
  if (!integrator_traits(options).unconditionally_stable) {
    const double omega_max = system.highest_circular_frequency();
    const double limit = max_stable_step(options, omega_max);
    if (s.solver.dt > limit)
      throw SpecError("solver.dt", format_number(s.solver.dt),
                      integrator_name(options) + " " + stability_condition(options) +
                          ": for the highest mode (" + format_number(omega_max / (2 * M_PI)) +
                          " Hz, omega_max = " + format_number(omega_max) +
                          " rad/s) dt must be <= " + format_number(limit) + " s");
  }
#ifdef VBI_LARGE_BRIDGE
  if (auto fused = make_large_bridge_integrator(options, system)) return fused;
#endif
  return make_integrator(options);
}

/// A caller's approach must be this crossing's: its steps, its vehicle DOFs, and the states from
/// the first recorded time `observe_from` [s] on.
void check_given_approach(const Approach& approach, long n_steps, Index n_dofs,
                          double observe_from) {
  if (approach.n_steps() != n_steps || approach.n_dofs() != n_dofs ||
      approach.kept_from() > observe_from)
    throw PreconditionError(
        "simulate_crossing",
        std::to_string(approach.n_steps()) + " steps of " + std::to_string(approach.n_dofs()) +
            " DOFs kept from t = " + format_number(approach.kept_from()) + " s",
        "the given approach must be this crossing's: " + std::to_string(n_steps) + " steps of " +
            std::to_string(n_dofs) + " DOFs kept from t <= " + format_number(observe_from) + " s");
}

/// Integrates `system` over n_steps, the approach first where the integrator allows. A vehicle
/// starts at rest in static equilibrium on the road under its wheels (and on the bridge, if it
/// starts there): static_start.hpp. A moving force starts with the bridge at rest, undeflected.
/// States before `observe_from` [s] need not reach `recorder` (which records none of them) unless
/// the approach's own checks call for it. `given` (may be null): the caller's approach.
void integrate_crossing(const Scenario& s, CrossingSystem& system, Integrator& integrator,
                        const Traffic* traffic, const RoadProfile& road, Observer& recorder,
                        double observe_from, long n_steps, const Approach* given,
                        CrossingResult& result) {
  State state;
  state.u = Vector::Zero(system.n_dofs());
  state.v = Vector::Zero(system.n_dofs());
  state.a = Vector::Zero(system.n_dofs());
  // The approach (analysis/approach.hpp): while every axle of every vehicle is off the bridge at
  // every time the integrator evaluates the system, the vehicles alone — the coupled system's
  // bridge rows are identically zero then. Without one (IDA, vehicles too large for
  // VehicleOnRoadSystem) the coupled system runs from t = 0 (its solve skips the bridge as well).
  const long n_approach = traffic != nullptr ? approach_steps(s, *traffic, n_steps) : 0;
  result.n_approach_steps = n_approach;
  if (n_approach == 0) {
    if (traffic != nullptr) set_static_start(system, 0.0, state);
    integrate(system, integrator, state, s.solver.dt, n_steps, recorder);
    return;
  }
  std::optional<Approach> own;
  if (given != nullptr)
    check_given_approach(*given, n_approach, traffic->n_dofs(), observe_from);
  else
    own.emplace(*traffic, road, s.solver, n_approach, observe_from);
  const Approach& approach = given != nullptr ? *given : *own;
  ApproachRecorder approach_recorder(system, recorder);
  approach.replay(approach_recorder);
  // Resuming takes the state as it is (Wilson-θ and Newmark carry nothing else from a step to
  // the next), so the crossing goes on as if its integrator had driven the approach itself.
  ApproachRecorder::embed(approach.end(), state);
  integrator.resume(system, state);
  integrate_steps(system, integrator, state, s.solver.dt, n_steps - n_approach, recorder);
}

}  // namespace

CrossingResult simulate_crossing(const Bridge& bridge, const Scenario& s, const RoadProfile& road,
                                 double record_from, BridgeSolver* shared_solver,
                                 const Approach* approach) {
  if (!(s.solver.dt > 0.0) || !std::isfinite(s.solver.dt))
    throw SpecError("solver.dt", format_number(s.solver.dt), "must be > 0 [s]");
  check_start(s);
  CrossingResult result;
  // The system does the physics; the recorder writes its rows (recording/).
  std::unique_ptr<CrossingSystem> system;
  std::unique_ptr<CrossingRecorder> rows;
  const ScenarioTraffic vehicles = scenario_traffic(s);
  const Traffic* traffic = vehicles.traffic.get();
  if (traffic != nullptr) {
    auto coupled = std::make_unique<VehicleBridgeSystem>(bridge, *traffic, road, shared_solver);
    rows = std::make_unique<VehicleCrossingRecorder>(*coupled, s.sensors);
    system = std::move(coupled);
    result.static_axle_loads = traffic->static_wheel_loads();
  } else {
    std::vector<MovingForce> forces;
    for (int k = 0; k < n_vehicles(s); ++k) {
      const VehicleMotion& m = motion_of(s, k);
      forces.push_back({std::get<MovingForceLoad>(load_of(s, k)).force, m.speed, m.start,
                        m.acceleration, m.profile, m.direction, m.start_time});
    }
    auto loaded = std::make_unique<MovingForceSystem>(bridge, forces);
    rows = std::make_unique<MovingForceRecorder>(*loaded, s.sensors);
    system = std::move(loaded);
  }
  result.end_time = crossing_end_time(s);
  wheel_path(s, result.end_time);  // refuses a run that outlasts a braking vehicle's stop
  if (traffic != nullptr) check_contact_resolved(s, *traffic, result.end_time);
  const long n_steps = step_count(result.end_time, s.solver.dt);
  std::unique_ptr<Integrator> integrator = checked_integrator(s, *system);

  result.probes = rows->probes();
  result.history = HistoryTable(probe_names(result.probes), static_cast<std::size_t>(n_steps + 1));
  const double record_time = record_start_time(record_from, s.solver.dt);
  HistoryRecorder recorder(*rows, result.history, record_time);
  GrowthGuard guarded(*system, recorder);
  integrate_crossing(s, *system, *integrator, traffic, road, guarded, record_time, n_steps,
                     approach, result);

  result.n_steps = n_steps;
  result.counters = system->counters();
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
