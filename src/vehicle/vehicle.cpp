#include "vbi/vehicle/vehicle.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

void validate(const VehicleSpec& spec) {
  // Single values (masses, stiffnesses > 0, dampings >= 0) are checked where the keys are read;
  // these are the invariants between them.
  const auto offsets_error = [](const std::string& value, const std::string& allowed) {
    return SpecError(ParameterId::vehicle_axle_offsets, value, allowed);
  };
  if (spec.axles.empty()) throw offsets_error("", "the vehicle needs at least one axle");
  if (!spec.pitch && spec.axles.size() != 1)
    throw offsets_error(std::to_string(spec.axles.size()) + " axles",
                        "a vehicle without pitch has exactly one axle");
  if (spec.pitch && spec.axles.size() < 2)
    throw offsets_error(std::to_string(spec.axles.size()) + " axle(s)",
                        "a vehicle with pitch needs at least two axles");
  for (std::size_t i = 1; i < spec.axles.size(); ++i)
    if (!(spec.axles[i].offset < spec.axles[i - 1].offset))
      throw offsets_error(
          format_number(spec.axles[i].offset),
          "axle offsets must decrease strictly from front to rear (axle spacing > 0)");
  if (spec.pitch && !(spec.axles.front().offset > 0.0 && spec.axles.back().offset < 0.0))
    throw offsets_error(format_number(spec.axles.front().offset),
                        "the body's centre of mass must lie between the front and the rear axle");
}

Vehicle::Vehicle(const VehicleSpec& spec) : spec_(spec) {
  validate(spec_);
  const int n_axles = static_cast<int>(spec_.axles.size());
  n_dofs_ = (spec_.pitch ? 2 : 1) + n_axles;
  mass_ = Matrix::Zero(n_dofs_, n_dofs_);
  suspension_stiffness_ = Matrix::Zero(n_dofs_, n_dofs_);
  suspension_damping_ = Matrix::Zero(n_dofs_, n_dofs_);
  mass_(0, 0) = spec_.body_mass;
  if (spec_.pitch) mass_(1, 1) = spec_.body_pitch_inertia;
  for (int i = 0; i < n_axles; ++i) {
    const Axle& a = spec_.axles[i];
    const Index u = axle_dof(i);
    mass_(u, u) = a.unsprung_mass;
    // Suspension elongation y_s + d θ − y_u: its gradient b over the vehicle DOFs.
    Vector b = Vector::Zero(n_dofs_);
    b[0] = 1.0;
    if (spec_.pitch) b[1] = a.offset;
    b[u] = -1.0;
    suspension_stiffness_ += a.suspension_stiffness * b * b.transpose();
    suspension_damping_ += a.suspension_damping * b * b.transpose();
  }
  stiffness_ = suspension_stiffness_;
  damping_ = suspension_damping_;
  for (int i = 0; i < n_axles; ++i) {
    stiffness_(axle_dof(i), axle_dof(i)) += spec_.axles[i].tyre_stiffness;
    damping_(axle_dof(i), axle_dof(i)) += spec_.axles[i].tyre_damping;
  }
  // Static equilibrium under gravity on a rigid road: K_v x = −g m (no moment about the CoG);
  // the tyre loads are then −k_t y_u (compression positive). Exact for any number of axles.
  Vector weight = Vector::Zero(n_dofs_);
  weight[0] = -spec_.body_mass * spec_.gravity;
  for (int i = 0; i < n_axles; ++i)
    weight[axle_dof(i)] = -spec_.axles[i].unsprung_mass * spec_.gravity;
  const Vector sag = stiffness_.ldlt().solve(weight);
  static_loads_.resize(n_axles);
  for (int i = 0; i < n_axles; ++i)
    static_loads_[i] = -spec_.axles[i].tyre_stiffness * sag[axle_dof(i)];
}

std::vector<double> Vehicle::rigid_ground_frequencies_hz() const {
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(stiffness_, mass_, Eigen::EigenvaluesOnly);
  std::vector<double> f(n_dofs_);
  for (Index i = 0; i < n_dofs_; ++i) f[i] = std::sqrt(eig.eigenvalues()[i]) / (2 * M_PI);
  return f;
}

}  // namespace vbi
