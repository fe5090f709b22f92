#pragma once
// The parts of the coupled residual and solve that VehicleBridgeSystem's residual() and solve()
// (vehicle_bridge_system.cpp) and its solve in parts (vehicle_bridge_split_solve.cpp) share: the
// vehicles' residual with the wheels' loads on the deck, the solve's set-up, and the wheel block
// (the file comment of vehicle_bridge_system.hpp). Defined here, not in one .cpp, so that each
// path inlines them (a call a step cost the seed crossings ~3 % of their time).

#include <cmath>

#include "vbi/coupling/vehicle_bridge_system.hpp"

namespace vbi {

namespace vehicle_bridge_detail {

/// κ = cc c_t + ck k_t: the tyre's coefficient in the effective matrix (file comment of the
/// header).
inline double tyre_coefficient(const EffectiveCoefficients& c, const TrafficWheel& wheel) {
  return c.damping * wheel.tyre_damping + c.stiffness * wheel.tyre_stiffness;
}

}  // namespace vehicle_bridge_detail

template <class Algebra>
inline void VehicleBridgeSystem::vehicle_residual(
    Algebra& algebra, double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a, VectorRef r_v,
    VectorRef r_b, std::vector<BandBridgeSolver::SweepEntry>* deck_loads) {
  const Index nv = traffic_.n_dofs();
  algebra.vehicle_force = algebra.mass.lazyProduct(a.tail(nv)) +
                          algebra.suspension_damping.lazyProduct(v.tail(nv)) +
                          algebra.suspension_stiffness.lazyProduct(u.tail(nv));
  r_v = -algebra.vehicle_force;
  locate_wheels(t);
  for (int i = 0; i < traffic_.n_wheels(); ++i) {
    const BeamLocation& loc = wheel_locations_[static_cast<std::size_t>(i)];
    const double f = tyre_force(i, t, loc, u, v);
    const TrafficWheel& wheel = traffic_.wheel(i);
    if (loc.on_beam) {
      const double load = f - wheel.static_load;
      if (deck_loads == nullptr) {
        loc.scatter(load, r_b);
      } else {  // the terms of the scatter, for a sweep to add (same order, same bits)
        for (int k = 0; k < 4; ++k)
          if (loc.dofs[k] >= 0) deck_loads->push_back({loc.dofs[k], 0, load * loc.shape[k]});
      }
    }
    r_v[wheel.dof] -= f;
  }
}

template <class Algebra>
inline bool VehicleBridgeSystem::begin_solve(Algebra& algebra, const EffectiveCoefficients& c,
                                             double t, ConstVectorRef b_v) {
  const Index nv = traffic_.n_dofs();
  wheels_on_.clear();
  locate_wheels(t);
  for (int i = 0; i < traffic_.n_wheels(); ++i)
    if (wheel_locations_[i].on_beam) wheels_on_.push_back(i);
  const int n_on = static_cast<int>(wheels_on_.size());
  const bool reduced = algebra.prepare_reduced(c, traffic_, wheels_on_);
  if (!reduced) {
    auto& s = algebra.schur[n_on];
    s.setZero();
    s.topLeftCorner(nv, nv) = algebra.effective(c);
    algebra.rhs[n_on].head(nv) = b_v;
  }
  return reduced;
}

template <class Algebra>
inline const typename Algebra::Column& VehicleBridgeSystem::solve_wheels(
    Algebra& algebra, const EffectiveCoefficients& c, double t, bool reduced, ConstVectorRef b_v,
    ConstVectorRef x0, VectorRef x_v) {
  const Index nv = traffic_.n_dofs();
  const int n_on = static_cast<int>(wheels_on_.size());
  for (int j = 0; j < n_on; ++j) wheel_speeds_[j] = traffic_.wheel_velocity(wheels_on_[j], t);
  // Row j of the wheel block: g_jᵀ z = κ_j N_j·z + ck c_j v_j N_j'·z for a bridge vector z (N_j
  // and N_j' share the wheel's four DOFs), with the signed speed of its vehicle.
  const auto g_weight = [&](int j) {
    return c.stiffness * traffic_.wheel(wheels_on_[j]).tyre_damping * wheel_speeds_[j];
  };
  const Matrix* inverse = bridge_solver_.dense_inverse();
  // g_jᵀ A⁻¹ N_k: from the columns solved for, or from A⁻¹'s entries.
  const auto g_dot_column = [&](int j, int k, double kappa) {
    const BeamLocation& row = wheel_locations_[wheels_on_[j]];
    if (inverse == nullptr) {
      const auto z = solution_columns_.col(1 + k);
      return kappa * row.interpolate(z) + g_weight(j) * row.interpolate_slope(z);
    }
    const BeamLocation& col = wheel_locations_[wheels_on_[k]];
    double w = 0.0, w_slope = 0.0;
    for (int a = 0; a < 4; ++a) {
      if (row.dofs[a] < 0) continue;
      double z_a = 0.0;  // (A⁻¹ N_k) at the row wheel's DOF a
      for (int b2 = 0; b2 < 4; ++b2)
        if (col.dofs[b2] >= 0) z_a += (*inverse)(row.dofs[a], col.dofs[b2]) * col.shape[b2];
      w += row.shape[a] * z_a;
      w_slope += row.shape_slope[a] * z_a;
    }
    return kappa * w + g_weight(j) * w_slope;
  };
  // q, the wheel unknowns (one per wheel on the bridge), and x_v.
  auto& q = algebra.wheel_solution[n_on];
  if (reduced) {
    // The k × k wheel block on A'_v⁻¹ (file comment): row j reads A'_v⁻¹ at wheel j's DOF.
    const auto& inv = algebra.reduced_inverse();
    auto& y = algebra.reduced_solution;
    y.noalias() = inv.lazyProduct(b_v);
    auto& w = algebra.wheel_block[n_on];
    auto& r = algebra.wheel_rhs[n_on];
    for (int j = 0; j < n_on; ++j) {
      const int i = wheels_on_[j];
      const TrafficWheel& axle = traffic_.wheel(i);
      const double kappa = vehicle_bridge_detail::tyre_coefficient(c, axle);
      for (int k = 0; k < n_on; ++k)
        w(j, k) =
            g_dot_column(j, k, kappa) + kappa * inv(axle.dof, traffic_.wheel(wheels_on_[k]).dof);
      w(j, j) += 1.0;
      const BeamLocation& loc = wheel_locations_[i];
      r[j] = kappa * loc.interpolate(x0) + g_weight(j) * loc.interpolate_slope(x0) -
             kappa * y[axle.dof];
    }
    if (n_on == 1) {
      q[0] = r[0] / w(0, 0);
    } else {
      algebra.wheel_lu[n_on].compute(w);
      q = algebra.wheel_lu[n_on].solve(r);
    }
    x_v = y;
    for (int k = 0; k < n_on; ++k) x_v += q[k] * inv.col(traffic_.wheel(wheels_on_[k]).dof);
    return q;
  }
  auto& s = algebra.schur[n_on];
  auto& rhs = algebra.rhs[n_on];
  auto& z = algebra.solution[n_on];
  for (int j = 0; j < n_on; ++j) {
    const int i = wheels_on_[j];
    const TrafficWheel& axle = traffic_.wheel(i);
    const double kappa = vehicle_bridge_detail::tyre_coefficient(c, axle);
    const Index u = axle.dof;
    s(u, u) -= kappa;
    s(u, nv + j) = -1.0;
    s(nv + j, u) = kappa;
    for (int k = 0; k < n_on; ++k) s(nv + j, nv + k) = g_dot_column(j, k, kappa);
    s(nv + j, nv + j) += 1.0;
    const BeamLocation& loc = wheel_locations_[i];
    rhs[nv + j] = kappa * loc.interpolate(x0) + g_weight(j) * loc.interpolate_slope(x0);
  }
  algebra.lu[n_on].compute(s);
  z = algebra.lu[n_on].solve(rhs);
  q = z.tail(n_on);
  x_v = z.head(nv);
  return q;
}

}  // namespace vbi
