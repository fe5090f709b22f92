#include "vbi/coupling/traffic.hpp"

#include <algorithm>
#include <limits>

#include "vbi/core/error.hpp"

namespace vbi {

Traffic::Traffic(std::vector<Member> members) : members_(std::move(members)) {
  if (members_.empty()) throw PreconditionError("Traffic", "0 vehicles", "needs at least one");
  for (int k = 0; k < n_vehicles(); ++k) {
    const Vehicle& v = *members_[k].vehicle;
    first_dof_.push_back(n_dofs_);
    first_wheel_.push_back(static_cast<int>(wheels_.size()));
    const double sign = members_[k].motion.sign();
    for (int i = 0; i < v.n_axles(); ++i) {
      const auto& a = v.axle(i);
      wheels_.push_back({k, i, n_dofs_ + v.axle_dof(i), v.distance_behind_front(i), sign,
                         a.tyre_stiffness, a.tyre_damping, v.static_axle_loads()[i]});
      static_loads_.push_back(v.static_axle_loads()[i]);
    }
    n_dofs_ += v.n_dofs();
  }
}

template <class Get>
Matrix Traffic::block_diagonal(Get get) const {
  if (n_vehicles() == 1) return get(vehicle(0));  // the vehicle's own, exactly
  Matrix m = Matrix::Zero(n_dofs_, n_dofs_);
  for (int k = 0; k < n_vehicles(); ++k) {
    const Matrix block = get(vehicle(k));
    m.block(first_dof_[k], first_dof_[k], block.rows(), block.cols()) = block;
  }
  return m;
}

Matrix Traffic::mass() const {
  return block_diagonal([](const Vehicle& v) { return Matrix(v.mass()); });
}
Matrix Traffic::damping() const {
  return block_diagonal([](const Vehicle& v) { return Matrix(v.damping()); });
}
Matrix Traffic::stiffness() const {
  return block_diagonal([](const Vehicle& v) { return Matrix(v.stiffness()); });
}
Matrix Traffic::suspension_damping() const {
  return block_diagonal([](const Vehicle& v) { return Matrix(v.suspension_damping()); });
}
Matrix Traffic::suspension_stiffness() const {
  return block_diagonal([](const Vehicle& v) { return Matrix(v.suspension_stiffness()); });
}

double Traffic::entry_time(double bridge_length) const {
  double t = std::numeric_limits<double>::infinity();
  for (const Member& m : members_)
    t = std::min(t, member_entry_time(m.motion, m.vehicle->length(), bridge_length));
  return t;
}

double Traffic::exit_time(double bridge_length) const {
  double t = 0.0;
  for (const Member& m : members_)
    t = std::max(t, member_exit_time(m.motion, m.vehicle->length(), bridge_length));
  return t;
}

double member_entry_time(const VehicleMotion& motion, double length, double bridge_length) {
  const double x_front = motion.start;
  const double x_last = x_front - motion.sign() * length;
  const bool on = std::max(x_front, x_last) >= 0.0 && std::min(x_front, x_last) <= bridge_length;
  if (on) return 0.0;
  return motion.time_at(motion.direction == Direction::forward ? 0.0 : bridge_length);
}

double member_exit_time(const VehicleMotion& motion, double length, double bridge_length) {
  return motion.time_at(motion.direction == Direction::forward ? bridge_length + length
                                                               : -length);
}

}  // namespace vbi
