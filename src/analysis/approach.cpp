#include "vbi/analysis/approach.hpp"

#include <algorithm>
#include <cmath>

#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/static_start.hpp"
#include "vbi/core/error.hpp"
#include "vbi/coupling/approach_propagator.hpp"
#include "vbi/coupling/growth_bounds.hpp"
#include "vbi/coupling/vehicle_on_road_system.hpp"
#include "vbi/time/integrator_registry.hpp"

namespace vbi {

/// Keeps the states a crossing may need: from kept_from on, and any beyond the bounds.
class Approach::Keeper final : public Observer {
 public:
  Keeper(Approach& approach, const Vector& bounds) : approach_(approach), bounds_(bounds) {}
  void observe(const State& s) override {
    if (!(s.t >= approach_.kept_from_) && !(s.u.array().abs() > bounds_.array()).any()) return;
    std::vector<double>& values = approach_.kept_values_;
    values.insert(values.end(), s.u.data(), s.u.data() + s.u.size());
    values.insert(values.end(), s.v.data(), s.v.data() + s.v.size());
    values.insert(values.end(), s.a.data(), s.a.data() + s.a.size());
    approach_.kept_times_.push_back(s.t);
    approach_.kept_steps_.push_back(s.step);
  }

 private:
  Approach& approach_;
  const Vector& bounds_;
};

Approach::Approach(const Traffic& traffic, const RoadProfile& road, const SolverSpec& solver,
                   long n_steps, double keep_from)
    : n_steps_(n_steps), kept_from_(keep_from) {
  VehicleOnRoadSystem system(traffic, road);
  const Index n = system.n_dofs();
  // Room for every state from keep_from on (the states beyond the bounds come only before a
  // failure).
  const long first_kept =
      std::clamp(static_cast<long>(std::floor(keep_from / solver.dt)), 0L, n_steps);
  const auto n_kept = static_cast<std::size_t>(n_steps - first_kept + 2);
  kept_values_.reserve(n_kept * static_cast<std::size_t>(3 * n));
  kept_times_.reserve(n_kept);
  kept_steps_.reserve(n_kept);

  State state;
  state.u = Vector::Zero(n);
  state.v = Vector::Zero(n);
  set_static_start(system, 0.0, state);
  const std::unique_ptr<Integrator> integrator = make_integrator(solver.integrator);
  const Vector bounds = vehicle_displacement_bounds(
      traffic, std::max(wheel_compression_scale(traffic), road.amplitude()));
  Keeper keeper(*this, bounds);
  start_integration(system, *integrator, state, keeper);
  // An affine integrator's steps as one fixed recurrence (approach_propagator.hpp); the others
  // step the vehicle-only system.
  const std::unique_ptr<ApproachPropagator> propagator =
      integrator_traits(solver.integrator).affine_step
          ? ApproachPropagator::extract(system, *integrator, solver.dt)
          : nullptr;
  if (propagator)
    propagator->advance(state, n_steps, keep_from, bounds, keeper, integrator->name());
  else
    integrate_steps(system, *integrator, state, solver.dt, n_steps, keeper);
  end_ = std::move(state);
}

void Approach::replay(Observer& observer) const {
  const Index n = n_dofs();
  State replayed = end_;
  for (std::size_t k = 0; k < kept_times_.size(); ++k) {
    const double* x = kept_values_.data() + k * static_cast<std::size_t>(3 * n);
    replayed.u = Eigen::Map<const Vector>(x, n);
    replayed.v = Eigen::Map<const Vector>(x + n, n);
    replayed.a = Eigen::Map<const Vector>(x + 2 * n, n);
    replayed.t = kept_times_[k];
    replayed.step = kept_steps_[k];
    observer.observe(replayed);
  }
}

long approach_steps(const Scenario& s, const Traffic& traffic, long n_steps) {
  const IntegratorTraits traits = integrator_traits(s.solver.integrator);
  if (!traits.can_resume || traffic.n_dofs() > VehicleOnRoadSystem::max_dofs) return 0;
  // The first wheel of any vehicle on the bridge (one vehicle: its front axle at x = 0), less
  // the step's evaluation lead.
  const double t_enter = traffic.entry_time(s.beam.total_length());
  return std::clamp(static_cast<long>(std::floor(t_enter / s.solver.dt - traits.evaluation_lead)),
                    0L, n_steps);
}

Approach drive_approach(const Scenario& s, const RoadProfile& road, double record_from) {
  const long n_steps = step_count(crossing_end_time(s), s.solver.dt);  // refuses a bad start
  const ScenarioTraffic vehicles = scenario_traffic(s);
  const long n_approach = vehicles.traffic ? approach_steps(s, *vehicles.traffic, n_steps) : 0;
  if (n_approach == 0)
    throw PreconditionError("drive_approach", "no approach",
                            "the crossing integrates its vehicles alone for no step (moving "
                            "forces, IDA, or a vehicle on the bridge from the start)");
  return Approach(*vehicles.traffic, road, s.solver, n_approach,
                  record_start_time(record_from, s.solver.dt));
}

}  // namespace vbi
