#include "vbi/coupling/growth_bounds.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "vbi/core/error.hpp"

namespace vbi {

double max_location_compliance(const BeamStructure& beam) {
  Eigen::SimplicialLDLT<SparseMatrix> mass(beam.mass());
  if (mass.info() != Eigen::Success)
    throw NumericalError("the bridge's mass matrix is not positive definite");
  const std::vector<double>& x = beam.node_positions();
  const std::size_t n_elements = x.size() - 1;
  const std::size_t stride = std::max<std::size_t>(1, n_elements / 2000);
  Vector n = Vector::Zero(beam.n_dofs());
  double best = 0.0;
  for (std::size_t e = 0; e < n_elements; e += stride) {
    for (const double at : {x[e], 0.5 * (x[e] + x[e + 1]), x[e + 1]}) {
      const BeamLocation loc = beam.locate(at);
      if (!loc.on_beam) continue;
      n.setZero();
      loc.scatter(1.0, n);
      best = std::max(best, n.dot(mass.solve(n)));
    }
  }
  return best;
}

double deck_static_scale(const BeamStructure& beam, double total_weight) {
  double ej_min = beam.element_bending_stiffness(0);
  for (int e = 1; e < beam.n_elements(); ++e)
    ej_min = std::min(ej_min, beam.element_bending_stiffness(e));
  const double length = beam.length();
  const double w = std::abs(total_weight);
  // The classic bound (both deck ends held vertically): the whole deck as one span.
  std::vector<double> held;  // positions of vertical restraints
  double softest_vertical = std::numeric_limits<double>::infinity();
  double softest_rotational = std::numeric_limits<double>::infinity();
  for (const Support& s : beam.supports()) {
    if (s.vertical.kind != SupportCondition::Kind::free) held.push_back(s.x);
    if (s.vertical.kind == SupportCondition::Kind::spring)
      softest_vertical = std::min(softest_vertical, s.vertical.stiffness);
    if (s.rotational.kind == SupportCondition::Kind::spring)
      softest_rotational = std::min(softest_rotational, s.rotational.stiffness);
  }
  double bending = length * length * length / 48.0;
  if (!held.empty()) {
    const double left = held.front(), right = length - held.back();
    bending = std::max(bending, std::max(left * left * left, right * right * right) / 3.0);
  }
  double scale = w * bending / ej_min;
  if (std::isfinite(softest_vertical)) scale += w / softest_vertical;
  if (std::isfinite(softest_rotational)) scale += w * length * length / softest_rotational;
  return scale;
}

Vector deck_displacement_bounds(const BeamStructure& beam, double scale) {
  double shortest = beam.length();
  for (double span : beam.spec().span_lengths) shortest = std::min(shortest, span);
  Vector bounds = Vector::Constant(beam.n_dofs(), growth_factor * scale);
  for (int node = 0; node < beam.n_nodes(); ++node) {
    const int rotation = beam.free_dof(node, 1);
    if (rotation >= 0) bounds[rotation] = growth_factor * 3.0 * scale / shortest;
  }
  return bounds;
}

std::string describe_deck_dof(const BeamStructure& beam, Index dof) {
  for (int node = 0; node < beam.n_nodes(); ++node)
    for (int k = 0; k < 2; ++k)
      if (beam.free_dof(node, k) == dof)
        return "bridge DOF " + std::to_string(dof) + " (" + (k == 0 ? "deflection" : "rotation") +
               " at x = " + format_number(beam.node_positions()[node]) + " m)";
  return "bridge DOF " + std::to_string(dof);
}

double wheel_compression_scale(const Traffic& traffic) {
  double compression = 0.0;
  for (int i = 0; i < traffic.n_wheels(); ++i) {
    const TrafficWheel& wheel = traffic.wheel(i);
    const double w = wheel.static_load;
    const auto& axle = traffic.vehicle(wheel.vehicle).axle(wheel.axle);
    compression = std::max(compression, w / axle.tyre_stiffness + w / axle.suspension_stiffness);
  }
  return compression;
}

Vector vehicle_displacement_bounds(const Traffic& traffic, double scale) {
  Vector bounds(traffic.n_dofs());
  for (int k = 0; k < traffic.n_vehicles(); ++k) {
    const Vehicle& vehicle = traffic.vehicle(k);
    double spacing = vehicle.length();
    for (int i = 1; i < vehicle.n_axles(); ++i)
      spacing = std::min(spacing,
                         vehicle.distance_behind_front(i) - vehicle.distance_behind_front(i - 1));
    auto own = bounds.segment(traffic.first_dof(k), vehicle.n_dofs());
    own.setConstant(growth_factor * scale);
    for (Index j = 0; j < vehicle.n_dofs(); ++j)
      if (vehicle.is_rotation(j)) own[j] = growth_factor * scale / spacing;
  }
  return bounds;
}

}  // namespace vbi
