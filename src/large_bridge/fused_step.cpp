// The fused step (docs/theory.md §4.8), and the plain step beside it for the steps it does not
// take (a bridge at rest with no wheel on it): Newmark-β's or Wilson-θ's whole step on a
// VehicleBridgeSystem with a band bridge solver in three passes over the bridge instead of the
// six of the integrator's passes (predictor, forces, forward sweep, backward sweep, wheel update,
// corrector with the finiteness check), with the same operations on each value in the same order:
//
//   1. ũ, ṽ only where the wheel terms of the residual read them (the vehicles' DOFs and each
//      wheel's four bridge DOFs), the vehicles' residual and the wheels' loads on the deck
//      (VehicleBridgeSystem::vehicle_residual);
//   2. one pass: the predictor, r_b = 0 − (M (0 + αṽ) + K (ũ + βṽ)) + the loads, and the forward
//      sweep of r_b beside those of the wheel columns N_j (BandBridgeSolver::forward_sweep);
//   3. one pass: the backward sweeps, giving x0 = A⁻¹ r_b and Y_j = A⁻¹ N_j;
//   4. the wheel block (q, x_v: VehicleBridgeSystem::finish_split_solve, the same as solve()'s);
//   5. one pass: a* = x0 − Σ q_j Y_j, the corrector from the old u, v, a (ũ and ṽ recomputed), and
//      the check that every new value is finite.

#include "fused_step.hpp"

#include <emmintrin.h>

#include <algorithm>
#include <cmath>

#include "../linalg/double_pair.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

/// Whether x is a NaN or an infinity, without a branch (x − x is 0 for a finite x, else NaN).
inline bool non_finite(double x) {
  const double d = x - x;
  return d != d;
}

/// The bridge's rows of step 5 with J wheel columns (J < 0: n_columns of them): a* = x0 − q_0 Y_0
/// − q_1 Y_1 − ... (solve()'s order), then the corrector, two rows at a time (the same operations
/// in each lane). Returns whether every value is finite.
template <int J, class Corrector>
bool correct_bridge(const Corrector& corrector, Index n, const double* __restrict x0,
                    const double* const* columns, const double* q, int n_columns,
                    double* __restrict u, double* __restrict v, double* __restrict a) {
  const int nc = J >= 0 ? J : n_columns;
  __m128d bad = _mm_setzero_pd();  // all ones in a lane once a value there was not finite
  const auto flag = [&](DoublePair x) {
    const DoublePair d = x - x;  // 0 for a finite x, else NaN
    bad = _mm_or_pd(bad, _mm_cmpunord_pd(d, d));
  };
  Index i = 0;
  for (; i + 2 <= n; i += 2) {
    if ((i & 7) == 0) {  // seven streams: more than the hardware prefetcher keeps up with
      constexpr Index ahead = 512;
      __builtin_prefetch(x0 + i + ahead);
      for (int c = 0; c < nc; ++c) __builtin_prefetch(columns[c] + i + ahead);
      __builtin_prefetch(u + i + ahead, 1);
      __builtin_prefetch(v + i + ahead, 1);
      __builtin_prefetch(a + i + ahead, 1);
    }
    DoublePair solved = load_pair(x0 + i);
    for (int c = 0; c < nc; ++c) solved = solved - q[c] * load_pair(columns[c] + i);
    DoublePair ui = load_pair(u + i), vi = load_pair(v + i), ai = load_pair(a + i);
    corrector.correct(ui, vi, ai, solved);
    store_pair(u + i, ui);
    store_pair(v + i, vi);
    store_pair(a + i, ai);
    flag(ui);
    flag(vi);
    flag(ai);
  }
  bool finite = _mm_movemask_pd(bad) == 0;
  for (; i < n; ++i) {
    double solved = x0[i];
    for (int c = 0; c < nc; ++c) solved = solved - q[c] * columns[c][i];
    corrector.correct(u[i], v[i], a[i], solved);
    finite = finite && !non_finite(u[i]) && !non_finite(v[i]) && !non_finite(a[i]);
  }
  return finite;
}

template <class Corrector>
bool correct_bridge_rows(const Corrector& corrector, Index n, const double* x0,
                         const double* const* columns, const double* q, int n_columns, double* u,
                         double* v, double* a) {
  switch (n_columns) {
    case 0:
      return correct_bridge<0>(corrector, n, x0, columns, q, 0, u, v, a);
    case 1:
      return correct_bridge<1>(corrector, n, x0, columns, q, 1, u, v, a);
    case 2:
      return correct_bridge<2>(corrector, n, x0, columns, q, 2, u, v, a);
    default:
      return correct_bridge<-1>(corrector, n, x0, columns, q, n_columns, u, v, a);
  }
}

/// Sorts by row, keeping the order of entries on one row (the loads' order of addition).
void sort_by_row(std::vector<BandBridgeSolver::SweepEntry>& entries) {
  // Insertion sort: a few entries a wheel, and std::stable_sort may allocate.
  for (std::size_t i = 1; i < entries.size(); ++i) {
    const BandBridgeSolver::SweepEntry e = entries[i];
    std::size_t j = i;
    for (; j > 0 && entries[j - 1].row > e.row; --j) entries[j] = entries[j - 1];
    entries[j] = e;
  }
}

}  // namespace

FusedStepWorkspace::FusedStepWorkspace(const VehicleBridgeSystem& system)
    : u_predicted(Vector::Zero(system.n_dofs())),
      v_predicted(Vector::Zero(system.n_dofs())),
      zero(Vector::Zero(system.n_dofs())),
      rhs(Vector::Zero(system.n_dofs())) {
  const int n_wheels = system.traffic().n_wheels();
  sweep_entries.reserve(8 * n_wheels);  // a load and a column entry on each of a wheel's 4 DOFs
  group_entries.reserve(8 * n_wheels);
  sweep_columns.resize(1 + n_wheels);
  wheel_columns.resize(n_wheels);
}

template <class Corrector>
bool take_fused_step(VehicleBridgeSystem& system, double t, const EffectiveCoefficients& c,
                     const LinearPredictor& predictor, const Corrector& corrector,
                     FusedStepWorkspace& work, State& state) {
  const Index nb = system.n_bridge_dofs(), nv = system.n_dofs() - nb;
  system.locate_wheels(t);
  const std::vector<BeamLocation>& wheels = system.wheel_locations();
  const bool any_on = std::any_of(wheels.begin(), wheels.end(),
                                  [](const BeamLocation& loc) { return loc.on_beam; });
  // A bridge at rest with no wheel on it: solve() moves only the vehicles, without a pass.
  if (!any_on && state.u.head(nb).isZero(0.0) && state.v.head(nb).isZero(0.0) &&
      state.a.head(nb).isZero(0.0))
    return false;
  Vector& u_predicted = work.u_predicted;
  Vector& v_predicted = work.v_predicted;

  // 1. ũ, ṽ where the wheel terms read them (the other entries of the work vectors are stale and
  // not read), the vehicles' residual and the deck loads.
  const auto predict_at = [&](Index i) {
    predictor.predict(state.u[i], state.v[i], state.a[i], u_predicted[i], v_predicted[i]);
  };
  for (Index i = nb; i < nb + nv; ++i) predict_at(i);
  for (const BeamLocation& loc : wheels)
    for (const int dof : loc.dofs)
      if (dof >= 0) predict_at(dof);
  auto r_v = work.rhs.tail(nv);
  work.sweep_entries.clear();
  system.vehicle_residual(t, u_predicted, v_predicted, work.zero, r_v, work.sweep_entries);

  // The solve's set-up; the wheel columns N_j (the values 0 + 1·N of solve()'s scatter).
  system.begin_split_solve(c, t, r_v);
  const std::vector<int>& on = system.wheels_on();
  const int n_on = static_cast<int>(on.size());
  work.sweep_columns[0] = {work.rhs.data(), 0};
  for (int j = 0; j < n_on; ++j) {
    const BeamLocation& loc = wheels[on[j]];
    Index start = nb;
    for (int k = 0; k < 4; ++k) {
      if (loc.dofs[k] < 0) continue;
      work.sweep_entries.push_back({loc.dofs[k], 1 + j, 0.0 + 1.0 * loc.shape[k]});
      start = std::min<Index>(start, loc.dofs[k]);
    }
    work.sweep_columns[1 + j] = {system.wheel_column(j), start};
  }
  sort_by_row(work.sweep_entries);

  // 2, 3. The sweeps, four columns at a time (each column's recurrence is its own: grouping
  // does not change a bit); the first group carries the forces.
  const BandBridgeSolver& band = *system.bridge_solver().band();
  const int n_columns = 1 + n_on;
  for (int first = 0; first < n_columns; first += 4) {
    const int count = std::min(4, n_columns - first);
    work.group_entries.clear();
    for (const auto& e : work.sweep_entries)
      if (e.column >= first && e.column < first + count)
        work.group_entries.push_back({e.row, e.column - first, e.value});
    band.forward_sweep(first == 0 ? &predictor : nullptr, state.u.data(), state.v.data(),
                       state.a.data(), work.group_entries.data(),
                       static_cast<int>(work.group_entries.size()),
                       work.sweep_columns.data() + first, count);
  }
  for (int first = 0; first < n_columns; first += 4)
    band.backward_sweep(work.sweep_columns.data() + first, std::min(4, n_columns - first));

  // 4. The wheel block; x_v goes into u_predicted's vehicle part, which is read no more.
  const Eigen::Map<const Vector> x0(work.rhs.data(), nb);
  auto x_v = u_predicted.tail(nv);
  const double* q = system.finish_split_solve(c, t, r_v, x0, x_v);

  // 5. a*, the corrector and the check: the bridge in one pass, then the vehicles.
  for (int j = 0; j < n_on; ++j) work.wheel_columns[j] = system.wheel_column(j);
  bool finite = correct_bridge_rows(corrector, nb, x0.data(), work.wheel_columns.data(), q, n_on,
                                    state.u.data(), state.v.data(), state.a.data());
  for (Index i = 0; i < nv; ++i) {
    double& u = state.u[nb + i];
    double& v = state.v[nb + i];
    double& a = state.a[nb + i];
    corrector.correct(u, v, a, x_v[i]);
    finite = finite && !non_finite(u) && !non_finite(v) && !non_finite(a);
  }
  if (!finite) throw NumericalError("the state is no longer finite");
  return true;
}

template <class Corrector>
void take_plain_step(VehicleBridgeSystem& system, double t, const EffectiveCoefficients& c,
                     const LinearPredictor& predictor, const Corrector& corrector,
                     FusedStepWorkspace& work, State& state) {
  predict_linear(state, predictor, work.u_predicted, work.v_predicted);
  system.residual(t, work.u_predicted, work.v_predicted, work.zero, work.rhs);
  // a* into u_predicted, which the corrector no longer reads (it recomputes ũ, ṽ).
  Vector& solved = work.u_predicted;
  system.solve(c, t, work.rhs, solved);
  FiniteCheck check;
  for (Index i = 0; i < state.u.size(); ++i) {
    corrector.correct(state.u[i], state.v[i], state.a[i], solved[i]);
    check.add(state.u[i]);
    check.add(state.v[i]);
    check.add(state.a[i]);
  }
  check.require_finite();
}

template bool take_fused_step<NewmarkCorrector>(VehicleBridgeSystem&, double,
                                                const EffectiveCoefficients&,
                                                const LinearPredictor&, const NewmarkCorrector&,
                                                FusedStepWorkspace&, State&);
template bool take_fused_step<WilsonCorrector>(VehicleBridgeSystem&, double,
                                               const EffectiveCoefficients&, const LinearPredictor&,
                                               const WilsonCorrector&, FusedStepWorkspace&, State&);
template void take_plain_step<NewmarkCorrector>(VehicleBridgeSystem&, double,
                                                const EffectiveCoefficients&,
                                                const LinearPredictor&, const NewmarkCorrector&,
                                                FusedStepWorkspace&, State&);
template void take_plain_step<WilsonCorrector>(VehicleBridgeSystem&, double,
                                               const EffectiveCoefficients&, const LinearPredictor&,
                                               const WilsonCorrector&, FusedStepWorkspace&, State&);

}  // namespace vbi
