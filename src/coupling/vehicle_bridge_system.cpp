#include "vbi/coupling/vehicle_bridge_system.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "../linalg/scaled_columns.hpp"
#include "vbi/core/error.hpp"
#include "vbi/coupling/growth_bounds.hpp"
#include "vbi/structure/modal_analysis.hpp"
#include "vehicle_bridge_solve_parts.hpp"

namespace vbi {

VehicleBridgeSystem::VehicleBridgeSystem(const Bridge& bridge, const Vehicle& vehicle,
                                         const RoadProfile& road, const VehicleMotion& motion,
                                         BridgeSolver* shared_solver)
    : VehicleBridgeSystem(bridge, Traffic(vehicle, motion), road, shared_solver) {}

VehicleBridgeSystem::VehicleBridgeSystem(const Bridge& bridge, const Traffic& traffic,
                                         const RoadProfile& road, BridgeSolver* shared_solver)
    : bridge_(bridge),
      traffic_(traffic),
      road_(road),
      n_bridge_(bridge.n_dofs()),
      own_solver_(shared_solver ? nullptr : make_bridge_solver(bridge)),
      bridge_solver_(shared_solver ? *shared_solver : *own_solver_),
      band_solver_(bridge_solver_.band()),
      factorizations_before_(bridge_solver_.n_factorizations()) {
  if (bridge_solver_.n_dofs() != n_bridge_)
    throw PreconditionError(
        "VehicleBridgeSystem", std::to_string(bridge_solver_.n_dofs()),
        "the shared solver is not this bridge's (" + std::to_string(n_bridge_) + " DOFs)");
  for (int k = 0; k < traffic_.n_vehicles(); ++k) {
    const double speed = traffic_.motion(k).speed;
    if (!(speed > 0.0))
      throw SpecError(k == 0 ? "vehicle.speed" : "traffic.speeds",
                      k == 0 ? format_number(speed)
                             : "vehicle " + std::to_string(k + 1) + ": " + format_number(speed),
                      "must be > 0 [m/s]");
  }
  if (traffic_.n_dofs() + traffic_.n_wheels() <= small_capacity)
    small_ = std::make_unique<SmallAlgebra>(traffic_);
  else
    large_ = std::make_unique<LargeAlgebra>(traffic_);
  const int n_wheels = traffic_.n_wheels();
  rhs_columns_ = Matrix::Zero(n_bridge_, 1 + n_wheels);
  solution_columns_ = Matrix::Zero(n_bridge_, 1 + n_wheels);
  wheel_locations_.resize(n_wheels);
  wheels_on_.reserve(n_wheels);
  wheel_speeds_.resize(n_wheels);
  column_inputs_.resize(1 + n_wheels);
  column_outputs_.resize(1 + n_wheels);
  term_scales_.resize(4 * n_wheels);
  term_columns_.resize(4 * n_wheels);

  // Growth bounds: the deck under the whole weight (every vehicle on it at once), the largest
  // static compression of a wheel and the road.
  double weight = 0.0;
  for (int i = 0; i < n_wheels; ++i) weight += traffic_.wheel(i).static_load;
  const double deck = deck_static_scale(bridge_.beam(), weight);
  const double scale = std::max({deck, wheel_compression_scale(traffic_), road_.amplitude()});
  bounds_.resize(n_dofs());
  bounds_.head(n_bridge_) =
      deck_displacement_bounds(bridge_.beam(), std::max(deck, road_.amplitude()));
  bounds_.tail(traffic_.n_dofs()) = vehicle_displacement_bounds(traffic_, scale);
}

std::string VehicleBridgeSystem::describe_dof(Index i) const {
  if (i < n_bridge_) return describe_deck_dof(bridge_.beam(), i);
  const Index v = i - n_bridge_;
  int k = traffic_.n_vehicles() - 1;
  while (k > 0 && traffic_.first_dof(k) > v) --k;
  const std::string& local = traffic_.vehicle(k).describe_dof(v - traffic_.first_dof(k));
  return traffic_.n_vehicles() == 1 ? local : "vehicle " + std::to_string(k + 1) + ": " + local;
}

template <class DenseMatrix, class DenseVector>
VehicleBridgeSystem::DenseAlgebra<DenseMatrix, DenseVector>::DenseAlgebra(const Traffic& traffic)
    : mass(traffic.mass()),
      damping(traffic.damping()),
      stiffness(traffic.stiffness()),
      suspension_damping(traffic.suspension_damping()),
      suspension_stiffness(traffic.suspension_stiffness()),
      effective_matrix(DenseMatrix::Zero(traffic.n_dofs(), traffic.n_dofs())),
      vehicle_force(DenseVector::Zero(traffic.n_dofs())) {
  for (int k = 0; k <= traffic.n_wheels(); ++k) {
    const Index n = traffic.n_dofs() + k;
    schur.push_back(DenseMatrix::Zero(n, n));
    lu.emplace_back(n);  // sized now: compute() on an n × n matrix then allocates nothing
    rhs.push_back(DenseVector::Zero(n));
    solution.push_back(DenseVector::Zero(n));
    wheel_block.push_back(DenseMatrix::Zero(k, k));
    wheel_lu.emplace_back(k);
    wheel_rhs.push_back(DenseVector::Zero(k));
    wheel_solution.push_back(DenseVector::Zero(k));
  }
  reduced[0].size(traffic);
  reduced_solution = DenseVector::Zero(traffic.n_dofs());
}

template <class DenseMatrix, class DenseVector>
void VehicleBridgeSystem::DenseAlgebra<DenseMatrix, DenseVector>::Reduced::size(
    const Traffic& traffic) {
  const Index nv = traffic.n_dofs();
  matrix = DenseMatrix::Zero(nv, nv);
  inverse = DenseMatrix::Zero(nv, nv);
  lu = Eigen::PartialPivLU<DenseMatrix>(nv);
  wheels.reserve(traffic.n_wheels());
}

template <class DenseMatrix, class DenseVector>
void VehicleBridgeSystem::DenseAlgebra<DenseMatrix, DenseVector>::keep_two_reduced(
    const Traffic& traffic) {
  if (reduced_two) return;
  reduced[1].size(traffic);
  reduced_two = true;
}

template <class DenseMatrix, class DenseVector>
bool VehicleBridgeSystem::DenseAlgebra<DenseMatrix, DenseVector>::prepare_reduced(
    const EffectiveCoefficients& c, const Traffic& traffic, const std::vector<int>& on) {
  Reduced* r = reduced_active;
  if (c == r->made_for && on == r->wheels) return r->usable;
  if (reduced_two) {  // the other one: it is for (c, on), or it was used longer ago
    reduced_active = r = r == &reduced[0] ? &reduced[1] : &reduced[0];
    if (c == r->made_for && on == r->wheels) return r->usable;
  }
  r->made_for = c;
  r->wheels.assign(on.begin(), on.end());  // capacity reserved: no allocation
  r->matrix = effective(c);
  for (int i : on) {
    const TrafficWheel& wheel = traffic.wheel(i);
    r->matrix(wheel.dof, wheel.dof) -= vehicle_bridge_detail::tyre_coefficient(c, wheel);
  }
  r->lu.compute(r->matrix);
  r->inverse = r->lu.inverse();
  // The 1-norm condition number from the matrix and its inverse (no estimator workspace). Below
  // 1e8 the reduction loses at most ~1e-8 relative. Measured: 23 for the seed quarter car, 132
  // for the half car and the multi-axle truck, with Wilson-θ, Newmark and IDA alike (A'_v is
  // mass-dominated: the body-to-axle mass ratio); a static step's A'_v is singular.
  const double norm = r->matrix.cwiseAbs().colwise().sum().maxCoeff();
  const double inverse_norm = r->inverse.cwiseAbs().colwise().sum().maxCoeff();
  r->usable = std::isfinite(inverse_norm) && norm * inverse_norm < reduced_condition_limit;
  return r->usable;
}

void VehicleBridgeSystem::keep_coefficient_sets(int count) {
  if (count < 2) return;
  bridge_solver_.keep_factorizations(2);
  if (small_)
    small_->keep_two_reduced(traffic_);
  else
    large_->keep_two_reduced(traffic_);
}

template <class DenseMatrix, class DenseVector>
const DenseMatrix& VehicleBridgeSystem::DenseAlgebra<DenseMatrix, DenseVector>::effective(
    const EffectiveCoefficients& c) {
  if (c != effective_for) {
    effective_matrix = c.mass * mass + c.damping * damping + c.stiffness * stiffness;
    effective_for = c;
  }
  return effective_matrix;
}

double VehicleBridgeSystem::tyre_force(int i, double t, const BeamLocation& loc, ConstVectorRef u,
                                       ConstVectorRef v) const {
  const TrafficWheel& axle = traffic_.wheel(i);
  const double x = axle_position(i, t);
  const Index dof = n_bridge_ + axle.dof;
  const double w = loc.interpolate(u);
  // The convective terms use the current signed speed of the wheel's vehicle.
  const double speed = traffic_.wheel_velocity(i, t);
  const double w_rate = loc.interpolate(v) + speed * loc.interpolate_slope(u);
  const double r = road_.elevation(x);
  const double r_rate = axle.tyre_damping != 0.0 ? speed * road_.slope(x) : 0.0;
  return axle.tyre_stiffness * (u[dof] - w - r) + axle.tyre_damping * (v[dof] - w_rate - r_rate);
}

double VehicleBridgeSystem::contact_force(int i, double t, ConstVectorRef u,
                                          ConstVectorRef v) const {
  const BeamLocation loc = bridge_.beam().locate(axle_position(i, t));
  return traffic_.wheel(i).static_load - tyre_force(i, t, loc, u, v);
}

void VehicleBridgeSystem::locate_wheels(double t) {
  if (t == located_at_) return;
  for (int i = 0; i < traffic_.n_wheels(); ++i)
    wheel_locations_[static_cast<std::size_t>(i)] = bridge_.beam().locate(axle_position(i, t));
  located_at_ = t;
}

void VehicleBridgeSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                   VectorRef r) {
  if (small_)
    residual_with(*small_, t, u, v, a, r);
  else
    residual_with(*large_, t, u, v, a, r);
}

template <class Algebra>
void VehicleBridgeSystem::residual_with(Algebra& algebra, double t, ConstVectorRef u,
                                        ConstVectorRef v, ConstVectorRef a, VectorRef r) {
  auto r_b = r.head(n_bridge_);
  // The bridge's own forces, r_b = 0 − (M a + C v + K u) in one pass; skipped while the bridge
  // is exactly at rest (a long approach costs nothing).
  const bool bridge_at_rest = u.head(n_bridge_).isZero(0.0) && v.head(n_bridge_).isZero(0.0) &&
                              a.head(n_bridge_).isZero(0.0);
  if (bridge_at_rest)
    r_b.setZero();
  else if (band_solver_ != nullptr)
    band_solver_->negated_forces(u.head(n_bridge_), v.head(n_bridge_), a.head(n_bridge_), r_b);
  else
    bridge_solver_.negated_forces(u.head(n_bridge_), v.head(n_bridge_), a.head(n_bridge_), r_b);
  vehicle_residual(algebra, t, u, v, a, r.tail(traffic_.n_dofs()), r_b, nullptr);
}

void VehicleBridgeSystem::apply(const EffectiveCoefficients& c, double t, ConstVectorRef x,
                                VectorRef y) {
  if (small_)
    apply_with(*small_, c, t, x, y);
  else
    apply_with(*large_, c, t, x, y);
}

template <class Algebra>
void VehicleBridgeSystem::apply_with(Algebra& algebra, const EffectiveCoefficients& c, double t,
                                     ConstVectorRef x, VectorRef y) {
  const Index nv = traffic_.n_dofs();
  auto y_b = y.head(n_bridge_);
  auto y_v = y.tail(nv);
  bridge_solver_.apply(c, x.head(n_bridge_), y_b);
  algebra.vehicle_force = algebra.effective(c).lazyProduct(x.tail(nv));
  y_v = algebra.vehicle_force;
  for (int i = 0; i < traffic_.n_wheels(); ++i) {
    const BeamLocation loc = bridge_.beam().locate(axle_position(i, t));
    if (!loc.on_beam) continue;
    const TrafficWheel& axle = traffic_.wheel(i);
    const double kappa = vehicle_bridge_detail::tyre_coefficient(c, axle);
    const double g_dot_x = kappa * loc.interpolate(x) + c.stiffness * axle.tyre_damping *
                                                            traffic_.wheel_velocity(i, t) *
                                                            loc.interpolate_slope(x);
    const double y_u = x[n_bridge_ + axle.dof];
    loc.scatter(g_dot_x - kappa * y_u, y_b);
    y_v[axle.dof] -= g_dot_x;
  }
}

void VehicleBridgeSystem::solve(const EffectiveCoefficients& c, double t, ConstVectorRef b,
                                VectorRef x) {
  if (small_)
    solve_with(*small_, c, t, b, x);
  else
    solve_with(*large_, c, t, b, x);
}

template <class Algebra>
void VehicleBridgeSystem::solve_with(Algebra& algebra, const EffectiveCoefficients& c, double t,
                                     ConstVectorRef b, VectorRef x) {
  const Index nv = traffic_.n_dofs();
  const bool reduced = begin_solve(algebra, c, t, b.tail(nv));
  const int n_on = static_cast<int>(wheels_on_.size());

  const auto b_b = b.head(n_bridge_);
  if (n_on == 0 && b_b.isZero(0.0)) {
    // Nothing acts on a bridge at rest: only the vehicle moves.
    ++n_vehicle_only_solves_;
    x.head(n_bridge_).setZero();
    if (reduced) {
      x.tail(nv).noalias() = algebra.reduced_inverse().lazyProduct(b.tail(nv));
      return;
    }
    auto& lu = algebra.lu[n_on];
    auto& z = algebra.solution[n_on];
    lu.compute(algebra.schur[n_on]);
    z = lu.solve(algebra.rhs[n_on]);
    x.tail(nv) = z;
    return;
  }

  bridge_solver_.factorize(c);
  const Matrix* inverse = bridge_solver_.dense_inverse();
  auto x_b = x.head(n_bridge_);
  // x0 = A⁻¹ b_b. A solver that solves in place (the band one) solves b_b straight into x_b,
  // which holds x0 until the wheels' update at the end: no copy of b_b in and of x0 out (two
  // passes over the bridge a step).
  const bool into_x = bridge_solver_.solves_in_place();
  if (!into_x) rhs_columns_.col(0) = b_b;
  // A small bridge keeps A⁻¹: a wheel's column A⁻¹ N_k is four columns of A⁻¹, so the Schur block
  // needs only the 4 × 4 entries of A⁻¹ under two wheels, and the bridge update four column
  // updates a wheel. Else the wheel columns are solved for beside b_b: zero but for the four
  // entries of their wheel, reset after the solve (a full setZero would be a pass a wheel).
  const int n_columns = inverse != nullptr ? 1 : 1 + n_on;
  for (int j = 0; j + 1 < n_columns; ++j)
    wheel_locations_[wheels_on_[j]].scatter(1.0, rhs_columns_.col(1 + j));
  if (into_x) {
    column_inputs_[0] = b_b.data();
    column_outputs_[0] = x_b.data();
    for (int j = 1; j < n_columns; ++j) {
      column_inputs_[j] = rhs_columns_.col(j).data();
      column_outputs_[j] = solution_columns_.col(j).data();
    }
    if (band_solver_ != nullptr)
      band_solver_->solve(column_inputs_.data(), column_outputs_.data(), n_columns);
    else
      bridge_solver_.solve(column_inputs_.data(), column_outputs_.data(), n_columns);
  } else {
    bridge_solver_.solve(rhs_columns_.data(), solution_columns_.data(), n_columns);
  }
  for (int j = 0; j + 1 < n_columns; ++j)
    for (const Index dof : wheel_locations_[wheels_on_[j]].dofs)
      if (dof >= 0) rhs_columns_(dof, 1 + j) = 0.0;
  const Eigen::Map<const Vector> x0(into_x ? x_b.data() : solution_columns_.col(0).data(),
                                    n_bridge_);
  const auto& q = solve_wheels(algebra, c, t, reduced, b.tail(nv), x0, x.tail(nv));
  if (!into_x) x_b = x0;
  if (inverse == nullptr) {
    for (int j = 0; j < n_on; ++j) x_b -= q[j] * solution_columns_.col(1 + j);
    return;
  }
  // Four columns of A⁻¹ a wheel (those of its element's DOFs), all in one pass over x_b.
  int n_terms = 0;
  for (int j = 0; j < n_on; ++j) {
    const BeamLocation& loc = wheel_locations_[wheels_on_[j]];
    for (int b2 = 0; b2 < 4; ++b2) {
      if (loc.dofs[b2] < 0) continue;
      term_scales_[n_terms] = q[j] * loc.shape[b2];
      term_columns_[n_terms] = inverse->col(loc.dofs[b2]).data();
      ++n_terms;
    }
  }
  subtract_scaled_columns(x_b.data(), n_bridge_, term_scales_.data(), term_columns_.data(),
                          n_terms);
}

SparseMatrix VehicleBridgeSystem::assemble_effective_matrix(const EffectiveCoefficients& c,
                                                            double t) const {
  const Index nv = traffic_.n_dofs();
  std::vector<Eigen::Triplet<double>> triplets;
  const SparseMatrix bridge_part =
      c.mass * bridge_.mass() + c.damping * bridge_.damping() + c.stiffness * bridge_.stiffness();
  for (int j = 0; j < bridge_part.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(bridge_part, j); it; ++it)
      triplets.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  const Matrix vehicle_part = c.mass * traffic_.mass() + c.damping * traffic_.damping() +
                              c.stiffness * traffic_.stiffness();
  for (Index r = 0; r < nv; ++r)
    for (Index q = 0; q < nv; ++q)
      if (vehicle_part(r, q) != 0.0)
        triplets.emplace_back(static_cast<int>(n_bridge_ + r), static_cast<int>(n_bridge_ + q),
                              vehicle_part(r, q));
  for (int i = 0; i < traffic_.n_wheels(); ++i) {
    const BeamLocation loc = bridge_.beam().locate(axle_position(i, t));
    if (!loc.on_beam) continue;
    const TrafficWheel& axle = traffic_.wheel(i);
    const double kappa = vehicle_bridge_detail::tyre_coefficient(c, axle);
    const double convective = c.stiffness * axle.tyre_damping * traffic_.wheel_velocity(i, t);
    const int u = static_cast<int>(n_bridge_ + axle.dof);
    for (int a = 0; a < 4; ++a) {
      if (loc.dofs[a] < 0) continue;
      const double g_a = kappa * loc.shape[a] + convective * loc.shape_slope[a];
      for (int b = 0; b < 4; ++b)  // N g^T on the bridge block
        if (loc.dofs[b] >= 0) triplets.emplace_back(loc.dofs[b], loc.dofs[a], loc.shape[b] * g_a);
      triplets.emplace_back(loc.dofs[a], u, -kappa * loc.shape[a]);  // −κ N e^T
      triplets.emplace_back(u, loc.dofs[a], -g_a);                   // −e g^T
    }
  }
  SparseMatrix a(n_dofs(), n_dofs());
  a.setFromTriplets(triplets.begin(), triplets.end());
  a.makeCompressed();
  return a;
}

double VehicleBridgeSystem::exit_time() const {
  return traffic_.exit_time(bridge_.beam().length());
}

double VehicleBridgeSystem::highest_circular_frequency() const {
  const double bridge = vbi::highest_circular_frequency(bridge_.stiffness(), bridge_.mass());
  double vehicle = 0.0;  // the stiffest vehicle on rigid ground
  for (int k = 0; k < traffic_.n_vehicles(); ++k)
    vehicle =
        std::max(vehicle, 2 * M_PI * traffic_.vehicle(k).rigid_ground_frequencies_hz().back());
  const double compliance = max_location_compliance(bridge_.beam());  // max Nᵀ M_b⁻¹ N [1/kg]
  double omega2 = std::max(bridge * bridge, vehicle * vehicle);
  for (int i = 0; i < traffic_.n_wheels(); ++i) {
    const TrafficWheel& w = traffic_.wheel(i);
    const auto& axle = traffic_.vehicle(w.vehicle).axle(w.axle);
    omega2 += axle.tyre_stiffness * (1.0 / axle.unsprung_mass + compliance);
  }
  return std::sqrt(omega2);
}

// Both algebras, with every member defined above: the coupled solve in parts
// (vehicle_bridge_split_solve.cpp) calls them from another translation unit, which GCC's inlining
// hid and clang's link does not.
template struct VehicleBridgeSystem::DenseAlgebra<VehicleBridgeSystem::SmallMatrix,
                                                  VehicleBridgeSystem::SmallVector>;
template struct VehicleBridgeSystem::DenseAlgebra<Matrix, Vector>;

}  // namespace vbi
