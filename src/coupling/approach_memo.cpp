#include "vbi/coupling/approach_memo.hpp"

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

// Exact comparisons throughout: a value that differs in its last bit, or a NaN, is another
// approach (a miss recomputes; it can never give a wrong answer).

bool same_wheel(const TrafficWheel& a, const TrafficWheel& b) {
  return a.vehicle == b.vehicle && a.axle == b.axle && a.dof == b.dof &&
         a.behind_front == b.behind_front && a.sign == b.sign &&
         a.tyre_stiffness == b.tyre_stiffness && a.tyre_damping == b.tyre_damping &&
         a.static_load == b.static_load;
}

/// A speed profile is compared by identity: the copies of one scenario share it.
bool same_motion(const VehicleMotion& a, const VehicleMotion& b) {
  return a.speed == b.speed && a.start == b.start && a.acceleration == b.acceleration &&
         a.profile == b.profile && a.direction == b.direction && a.start_time == b.start_time;
}

bool same_vector(const Vector& a, const Vector& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}

bool same_matrix(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

/// Forwards every state to `target` and keeps a copy (u, v, a, t, step).
class ObservedStates final : public Observer {
 public:
  explicit ObservedStates(Observer& target) : target_(target) {}
  void observe(const State& s) override {
    const Index n = s.u.size();
    for (Index i = 0; i < n; ++i) values.push_back(s.u[i]);
    for (Index i = 0; i < n; ++i) values.push_back(s.v[i]);
    for (Index i = 0; i < n; ++i) values.push_back(s.a[i]);
    times.push_back(s.t);
    steps.push_back(s.step);
    target_.observe(s);
  }
  std::vector<double> values;  ///< 3 n a state
  std::vector<double> times;   ///< [s]
  std::vector<long> steps;

 private:
  Observer& target_;
};

}  // namespace

struct ApproachMemo::Entry {
  // What the approach depends on: the recurrence, the road forces' wheels and motions, the start
  // and the arguments.
  Matrix transition, input;
  double offset = 0.0, dt = 0.0;  ///< [s]
  std::vector<TrafficWheel> wheels;
  std::vector<VehicleMotion> motions;
  std::vector<int> first_wheels;
  State start;
  long n_steps = 0;
  double observe_from = 0.0;  ///< [s]
  Vector bounds;              ///< [m, rad]
  // What it gave.
  State end;
  std::vector<double> observed_values;  ///< u, v, a of each observed state
  std::vector<double> observed_times;   ///< [s]
  std::vector<long> observed_steps;

  bool matches(const ApproachPropagator& p, const State& s, long n, double from,
               const Vector& b) const {
    const Traffic& traffic = p.system().traffic();
    if (n != n_steps || from != observe_from || p.dt() != dt || p.evaluation_offset() != offset ||
        s.t != start.t || s.step != start.step || !same_vector(s.u, start.u) ||
        !same_vector(s.v, start.v) || !same_vector(s.a, start.a) || !same_vector(b, bounds) ||
        !same_matrix(p.transition(), transition) || !same_matrix(p.input(), input) ||
        traffic.n_wheels() != static_cast<int>(wheels.size()) ||
        traffic.n_vehicles() != static_cast<int>(motions.size()))
      return false;
    for (int i = 0; i < traffic.n_wheels(); ++i)
      if (!same_wheel(traffic.wheel(i), wheels[static_cast<std::size_t>(i)])) return false;
    for (int k = 0; k < traffic.n_vehicles(); ++k)
      if (!same_motion(traffic.motion(k), motions[static_cast<std::size_t>(k)]) ||
          traffic.first_wheel(k) != first_wheels[static_cast<std::size_t>(k)])
        return false;
    return true;
  }
};

ApproachMemo::ApproachMemo(const RoadProfile& road, std::size_t capacity)
    : road_(road), capacity_(capacity > 0 ? capacity : 1) {}

ApproachMemo::~ApproachMemo() = default;

void ApproachMemo::advance(const ApproachPropagator& propagator, State& state, long n_steps,
                           double observe_from, const Vector& bounds, Observer& observer,
                           const std::string& integrator_name) {
  if (&propagator.system().road() != &road_)
    throw PreconditionError("ApproachMemo::advance", "another road",
                            "the propagator's vehicles must drive the memo's road");
  for (const Entry& e : entries_) {
    if (!e.matches(propagator, state, n_steps, observe_from, bounds)) continue;
    // The observed states in their order, in one state object as the recurrence hands them.
    const Index n = state.u.size();
    State replay = e.start;
    for (std::size_t k = 0; k < e.observed_times.size(); ++k) {
      const double* x = e.observed_values.data() + k * static_cast<std::size_t>(3 * n);
      replay.u = Eigen::Map<const Vector>(x, n);
      replay.v = Eigen::Map<const Vector>(x + n, n);
      replay.a = Eigen::Map<const Vector>(x + 2 * n, n);
      replay.t = e.observed_times[k];
      replay.step = e.observed_steps[k];
      observer.observe(replay);
    }
    state.t = e.end.t;
    state.step = e.end.step;
    state.u = e.end.u;
    state.v = e.end.v;
    state.a = e.end.a;
    ++n_replayed_;
    return;
  }
  Entry e;
  e.start = state;
  ObservedStates observed(observer);
  propagator.advance(state, n_steps, observe_from, bounds, observed, integrator_name);
  ++n_computed_;
  const Traffic& traffic = propagator.system().traffic();
  e.transition = propagator.transition();
  e.input = propagator.input();
  e.offset = propagator.evaluation_offset();
  e.dt = propagator.dt();
  for (int i = 0; i < traffic.n_wheels(); ++i) e.wheels.push_back(traffic.wheel(i));
  for (int k = 0; k < traffic.n_vehicles(); ++k) {
    e.motions.push_back(traffic.motion(k));
    e.first_wheels.push_back(traffic.first_wheel(k));
  }
  e.n_steps = n_steps;
  e.observe_from = observe_from;
  e.bounds = bounds;
  e.end = state;
  e.observed_values = std::move(observed.values);
  e.observed_times = std::move(observed.times);
  e.observed_steps = std::move(observed.steps);
  if (entries_.size() == capacity_) entries_.erase(entries_.begin());
  entries_.push_back(std::move(e));
}

}  // namespace vbi
