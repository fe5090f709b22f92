#include "vbi/coupling/approach_propagator.hpp"

#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/time/time_loop.hpp"

namespace vbi {
namespace {

/// The vehicles with the road replaced by a given wheel force: residual −M a − C v − K u + F,
/// the effective matrices those of `system`. It records when the integrator evaluates it.
class ForcedProbe final : public SecondOrderSystem {
 public:
  explicit ForcedProbe(VehicleOnRoadSystem& system)
      : system_(system), force_(Vector::Zero(system.n_dofs())), work_(system.n_dofs()) {}

  Index n_dofs() const override { return system_.n_dofs(); }
  void residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                VectorRef r) override {
    ++n_evaluations_;
    evaluated_at_ = t;
    system_.apply({1.0, 0.0, 0.0}, t, a, r);
    system_.apply({0.0, 1.0, 0.0}, t, v, work_);
    r += work_;
    system_.apply({0.0, 0.0, 1.0}, t, u, work_);
    r += work_;
    r = force_ - r;
  }
  void apply(const EffectiveCoefficients& c, double t, ConstVectorRef x, VectorRef y) override {
    system_.apply(c, t, x, y);
  }
  void solve(const EffectiveCoefficients& c, double t, ConstVectorRef b, VectorRef x) override {
    system_.solve(c, t, b, x);
  }
  void keep_coefficient_sets(int count) override { system_.keep_coefficient_sets(count); }

  Vector& force() { return force_; }
  int n_evaluations() const { return n_evaluations_; }
  double evaluated_at() const { return evaluated_at_; }
  void reset_record() { n_evaluations_ = 0; }

 private:
  VehicleOnRoadSystem& system_;
  Vector force_;  ///< F [N]
  Vector work_;
  int n_evaluations_ = 0;
  double evaluated_at_ = 0.0;  ///< [s]
};

// Sizes known at compile time: the quarter car (2 DOFs, 1 wheel) and the half car (4, 2).
// Anything else uses capacity-bounded storage of the largest vehicle the approach system takes.
constexpr int max_states = 3 * static_cast<int>(VehicleOnRoadSystem::max_dofs);
constexpr int max_wheels = static_cast<int>(VehicleOnRoadSystem::max_dofs);

template <int Rows, int Cols, int MaxRows, int MaxCols>
using MatrixOf = Eigen::Matrix<double, Rows, Cols, 0, MaxRows, MaxCols>;

}  // namespace

std::unique_ptr<ApproachPropagator> ApproachPropagator::extract(VehicleOnRoadSystem& system,
                                                                Integrator& integrator, double dt) {
  const Index n = system.n_dofs();
  const int wheels = system.traffic().n_wheels();
  std::unique_ptr<ApproachPropagator> p(new ApproachPropagator(system, dt));
  p->transition_.resize(3 * n, 3 * n);
  p->input_.resize(3 * n, wheels);
  ForcedProbe probe(system);
  State unit;
  unit.u = Vector::Zero(n);
  unit.v = Vector::Zero(n);
  unit.a = Vector::Zero(n);
  integrator.resume(probe, unit);
  bool first = true;
  // One step from x = e_k (F = 0) is column k of Φ; from x = 0 with a unit force on wheel j's
  // DOF, column j of Γ. The step must evaluate the system once, always at the same τ.
  const auto step_from = [&](Index state_index, int wheel, auto column) {
    unit.t = 0.0;
    unit.step = 0;
    unit.u.setZero();
    unit.v.setZero();
    unit.a.setZero();
    probe.force().setZero();
    if (state_index >= 0) {
      Vector* parts[3] = {&unit.u, &unit.v, &unit.a};
      (*parts[state_index / n])[state_index % n] = 1.0;
    } else {
      probe.force()[system.traffic().wheel(wheel).dof] = 1.0;
    }
    probe.reset_record();
    integrator.step(probe, dt, unit);
    if (probe.n_evaluations() != 1) return false;
    if (first) p->offset_ = probe.evaluated_at();
    if (probe.evaluated_at() != p->offset_) return false;
    first = false;
    column << unit.u, unit.v, unit.a;
    return true;
  };
  for (Index k = 0; k < 3 * n; ++k)
    if (!step_from(k, -1, p->transition_.col(k))) return nullptr;
  for (int j = 0; j < wheels; ++j)
    if (!step_from(-1, j, p->input_.col(j))) return nullptr;
  if (!(p->offset_ > 0.0) || !p->transition_.allFinite() || !p->input_.allFinite())
    return nullptr;
  return p;
}

template <int States, int Wheels>
void ApproachPropagator::advance_fixed(State& state, long n_steps, double observe_from,
                                       const Vector& bounds, Observer& observer,
                                       const std::string& integrator_name) const {
  constexpr int max_rows = States == Eigen::Dynamic ? max_states : States;
  constexpr int max_cols = Wheels == Eigen::Dynamic ? max_wheels : Wheels;
  const Index n = state.u.size();
  const auto rows = static_cast<int>(3 * n);
  const auto wheels = static_cast<int>(input_.cols());
  const MatrixOf<States, States, max_rows, max_rows> phi = transition_;
  const MatrixOf<States, Wheels, max_rows, max_cols> gamma = input_;
  MatrixOf<States, 1, max_rows, 1> x(rows), next(rows);
  MatrixOf<Wheels, 1, max_cols, 1> g(wheels);
  x << state.u, state.v, state.a;
  const auto write_back = [&] {
    state.u = x.head(n);
    state.v = x.segment(n, n);
    state.a = x.tail(n);
  };
  // The time loop's grid: t_n = origin + n dt, never accumulated (time_loop.hpp).
  const double origin = time_origin(state, dt_);
  for (long i = 0; i < n_steps; ++i) {
    system_.road_forces(state.t + offset_, g.data());
    next.noalias() = phi.lazyProduct(x) + gamma.lazyProduct(g);
    x = next;
    ++state.step;
    state.t = origin + static_cast<double>(state.step) * dt_;
    // One pass: a NaN or an infinity anywhere makes the sum non-finite.
    if (!std::isfinite(x.sum())) {
      write_back();
      throw_non_finite_state(integrator_name, state.step, state.t);
    }
    if (state.t >= observe_from || (x.head(n).array().abs() > bounds.array()).any()) {
      write_back();
      observer.observe(state);
    }
  }
  write_back();
}

void ApproachPropagator::advance(State& state, long n_steps, double observe_from,
                                 const Vector& bounds, Observer& observer,
                                 const std::string& integrator_name) const {
  if (state.u.size() != transition_.rows() / 3 || bounds.size() != state.u.size())
    throw PreconditionError("ApproachPropagator::advance",
                            std::to_string(state.u.size()) + " DOFs",
                            "the state and the bounds must have the propagator's " +
                                std::to_string(transition_.rows() / 3) + " DOFs");
  const Index wheels = input_.cols();
  if (transition_.rows() == 6 && wheels == 1)
    advance_fixed<6, 1>(state, n_steps, observe_from, bounds, observer, integrator_name);
  else if (transition_.rows() == 12 && wheels == 2)
    advance_fixed<12, 2>(state, n_steps, observe_from, bounds, observer, integrator_name);
  else
    advance_fixed<Eigen::Dynamic, Eigen::Dynamic>(state, n_steps, observe_from, bounds, observer,
                                                  integrator_name);
}

}  // namespace vbi
