#include "vbi/analysis/crossing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vbi/analysis/growth_guard.hpp"
#include "vbi/analysis/static_start.hpp"
#include "vbi/core/error.hpp"
#include "vbi/coupling/approach_memo.hpp"
#include "vbi/coupling/approach_propagator.hpp"
#include "vbi/coupling/vehicle_on_road_system.hpp"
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
      throw SpecError(ParameterId::traffic_models,
                      label + (vehicle_of(s) ? "moving_force" : "a vehicle"),
                      "all vehicles or all moving forces: not a mix (vehicle 1 is " +
                          std::string(vehicle_of(s) ? "a vehicle" : "moving_force") + ")");
    if (!std::isfinite(m.start))
      throw SpecError(start_parameter(k), label + format_number(m.start), "must be finite [m]");
    if (!(m.start_time >= 0.0) || !std::isfinite(m.start_time))
      throw SpecError(ParameterId::traffic_start_times, label + format_number(m.start_time),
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
      throw SpecError(ParameterId::solver_dt, format_number(s.solver.dt),
                      integrator_name(options) +
                          " with these parameters is only conditionally stable: for the highest "
                          "mode (" +
                          format_number(omega_max / (2 * M_PI)) +
                          " Hz) dt must be <= " + format_number(limit) + " s");
  }
#ifdef VBI_LARGE_BRIDGE
  if (auto fused = make_large_bridge_integrator(options, system)) return fused;
#endif
  return make_integrator(options);
}

/// Integrates `system` over n_steps, the approach first where the integrator allows. A vehicle
/// starts at rest in static equilibrium on the road under its wheels (and on the bridge, if it
/// starts there): static_start.hpp. A moving force starts with the bridge at rest, undeflected.
/// States before `observe_from` [s] need not reach `recorder` (which records none of them) unless
/// the approach's own checks call for it. `approaches` (may be null): the memo of `road`.
void integrate_crossing(const Scenario& s, CrossingSystem& system, Integrator& integrator,
                        const Traffic* traffic, const RoadProfile& road, Observer& recorder,
                        double observe_from, long n_steps, ApproachMemo* approaches,
                        CrossingResult& result) {
  State state;
  state.u = Vector::Zero(system.n_dofs());
  state.v = Vector::Zero(system.n_dofs());
  state.a = Vector::Zero(system.n_dofs());
  // The approach: while every axle of every vehicle is off the bridge at every time the
  // integrator evaluates the system (t_n + lead Δt), integrate the vehicles alone — the coupled
  // system's bridge rows are identically zero then. An integrator that cannot resume (IDA), or
  // vehicles too large for VehicleOnRoadSystem, keep the coupled system (whose solve then skips
  // the bridge as well).
  const IntegratorTraits traits = integrator_traits(s.solver.integrator);
  long n_approach = 0;
  if (traffic != nullptr && traits.can_resume &&
      traffic->n_dofs() <= VehicleOnRoadSystem::max_dofs) {
    // The first wheel of any vehicle on the bridge (one vehicle: its front axle at x = 0).
    const double t_enter = traffic->entry_time(s.beam.total_length());
    n_approach = std::clamp(
        static_cast<long>(std::floor(t_enter / s.solver.dt - traits.evaluation_lead)), 0L, n_steps);
  }
  if (n_approach > 0) {
    VehicleOnRoadSystem approach(*traffic, road);
    ApproachRecorder approach_recorder(system, recorder);
    State vehicle_state;
    vehicle_state.u = Vector::Zero(approach.n_dofs());
    vehicle_state.v = Vector::Zero(approach.n_dofs());
    set_static_start(approach, 0.0, vehicle_state);
    start_integration(approach, integrator, vehicle_state, approach_recorder);
    // An affine integrator's steps as one fixed recurrence (approach_propagator.hpp); the others
    // step the vehicle-only system.
    const std::unique_ptr<ApproachPropagator> propagator =
        traits.affine_step ? ApproachPropagator::extract(approach, integrator, s.solver.dt)
                           : nullptr;
    if (propagator) {
      const Vector bounds = system.displacement_bounds().tail(approach.n_dofs());
      if (approaches != nullptr)
        approaches->advance(*propagator, vehicle_state, n_approach, observe_from, bounds,
                            approach_recorder, integrator.name());
      else
        propagator->advance(vehicle_state, n_approach, observe_from, bounds, approach_recorder,
                            integrator.name());
    } else {
      integrate_steps(approach, integrator, vehicle_state, s.solver.dt, n_approach,
                      approach_recorder);
    }
    ApproachRecorder::embed(vehicle_state, state);
    integrator.resume(system, state);
    integrate_steps(system, integrator, state, s.solver.dt, n_steps - n_approach, recorder);
  } else {
    if (traffic != nullptr) set_static_start(system, 0.0, state);
    integrate(system, integrator, state, s.solver.dt, n_steps, recorder);
  }
  result.n_approach_steps = n_approach;
}

}  // namespace

CrossingResult simulate_crossing(const Bridge& bridge, const Scenario& s, const RoadProfile& road,
                                 double record_from, BridgeSolver* shared_solver,
                                 ApproachMemo* approaches) {
  if (!(s.solver.dt > 0.0) || !std::isfinite(s.solver.dt))
    throw SpecError(ParameterId::solver_dt, format_number(s.solver.dt), "must be > 0 [s]");
  check_start(s);
  CrossingResult result;
  std::unique_ptr<CrossingSystem> system;
  std::vector<std::unique_ptr<Vehicle>> vehicles;  // every vehicle, vehicle 1 first
  std::unique_ptr<Traffic> traffic;
  if (vehicle_of(s) != nullptr) {
    std::vector<Traffic::Member> members;
    for (int k = 0; k < n_vehicles(s); ++k) {
      vehicles.push_back(std::make_unique<Vehicle>(std::get<VehicleSpec>(load_of(s, k))));
      members.push_back({vehicles.back().get(), motion_of(s, k)});
    }
    traffic = std::make_unique<Traffic>(std::move(members));
    system =
        std::make_unique<VehicleBridgeSystem>(bridge, *traffic, road, shared_solver, s.sensors);
    result.static_axle_loads = traffic->static_wheel_loads();
  } else {
    std::vector<MovingForce> forces;
    for (int k = 0; k < n_vehicles(s); ++k) {
      const VehicleMotion& m = motion_of(s, k);
      forces.push_back({std::get<MovingForceLoad>(load_of(s, k)).force, m.speed, m.start,
                        m.acceleration, m.profile, m.direction, m.start_time});
    }
    system = std::make_unique<MovingForceSystem>(bridge, forces, s.sensors);
  }
  result.end_time = crossing_end_time(s);
  wheel_path(s, result.end_time);  // refuses a run that outlasts a braking vehicle's stop
  const long n_steps = step_count(result.end_time, s.solver.dt);
  std::unique_ptr<Integrator> integrator = checked_integrator(s, *system);

  result.probes = system->probes();
  result.history = HistoryTable(probe_names(result.probes), static_cast<std::size_t>(n_steps + 1));
  // Rows from the first step at or after record_from (half a step of slack for round-off).
  const double record_time =
      record_from > 0 ? (std::ceil(record_from / s.solver.dt - 1e-9) - 0.5) * s.solver.dt : -1.0;
  HistoryRecorder recorder(*system, result.history, record_time);
  GrowthGuard guarded(*system, recorder);
  integrate_crossing(s, *system, *integrator, traffic.get(), road, guarded, record_time, n_steps,
                     approaches, result);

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
