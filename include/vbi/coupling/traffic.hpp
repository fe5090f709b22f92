#pragma once
/// \file
/// The vehicles on the road at one time: each with its own model and motion (start, start time,
/// speed, acceleration, direction; vehicle_motion.hpp), their DOFs stacked in order (vehicle 1
/// first) into one block-diagonal vehicle system q = [q_1; q_2; ...], and the table of all their
/// wheels (global wheel w = vehicle k's axle i, numbered vehicle by vehicle, front axle first).
/// The vehicles do not interact except through the deck (and not at all off it): the coupled
/// system sees one vehicle system with Σ n_axles wheels. One vehicle is the plain crossing, with
/// exactly its arithmetic. docs/theory.md §1.4.

#include <vector>

#include "vbi/linalg/sparse.hpp"
#include "vbi/vehicle/vehicle.hpp"
#include "vbi/vehicle/vehicle_motion.hpp"

namespace vbi {

/// One wheel (axle) of the traffic, with what the coupling needs of it.
struct TrafficWheel {
  int vehicle = 0;             ///< 0-based vehicle
  int axle = 0;                ///< 0-based axle of that vehicle (0 = its front axle)
  Index dof = 0;               ///< the axle's DOF in the stacked vehicle DOFs
  double behind_front = 0.0;   ///< distance behind the vehicle's front axle [m], >= 0
  double sign = 1.0;           ///< +1 forward, −1 backward (the axle is at x_front − sign d)
  double tyre_stiffness = 0.0;  ///< k_t [N/m]
  double tyre_damping = 0.0;    ///< c_t [N s/m]
  double static_load = 0.0;     ///< W [N], downward
};

class Traffic {
 public:
  struct Member {
    const Vehicle* vehicle = nullptr;  ///< must outlive the Traffic
    VehicleMotion motion;
  };
  /// At least one member (PreconditionError otherwise).
  explicit Traffic(std::vector<Member> members);
  /// One vehicle.
  Traffic(const Vehicle& vehicle, const VehicleMotion& motion) : Traffic({{&vehicle, motion}}) {}

  int n_vehicles() const { return static_cast<int>(members_.size()); }
  const Vehicle& vehicle(int k) const { return *members_[k].vehicle; }
  const VehicleMotion& motion(int k) const { return members_[k].motion; }
  /// Σ of the vehicles' DOFs, and the first DOF of vehicle k in the stacked vector.
  Index n_dofs() const { return n_dofs_; }
  Index first_dof(int k) const { return first_dof_[k]; }

  int n_wheels() const { return static_cast<int>(wheels_.size()); }
  const TrafficWheel& wheel(int w) const { return wheels_[w]; }
  int first_wheel(int k) const { return first_wheel_[k]; }
  /// x of wheel w at t [m]: x_front(t) − sign d (exactly x_front − d forward).
  double wheel_position(int w, double t) const {
    const TrafficWheel& wheel = wheels_[w];
    return members_[wheel.vehicle].motion.position(t) - wheel.sign * wheel.behind_front;
  }
  /// Signed velocity of wheel w at t [m/s] (its vehicle's).
  double wheel_velocity(int w, double t) const {
    return members_[wheels_[w].vehicle].motion.velocity(t);
  }
  /// W of every wheel [N], in wheel order.
  const std::vector<double>& static_wheel_loads() const { return static_loads_; }

  /// The block-diagonal vehicle matrices (each vehicle's own on the diagonal).
  Matrix mass() const;
  Matrix damping() const;
  Matrix stiffness() const;
  Matrix suspension_damping() const;
  Matrix suspension_stiffness() const;

  /// The first time any wheel is on a deck [0, bridge_length] [s] (0 if one is at t = 0).
  double entry_time(double bridge_length) const;
  /// The time the last wheel of the last vehicle leaves it [s] (+infinity if one stops first).
  double exit_time(double bridge_length) const;

 private:
  template <class Get>
  Matrix block_diagonal(Get get) const;
  std::vector<Member> members_;
  std::vector<Index> first_dof_;
  std::vector<int> first_wheel_;
  std::vector<TrafficWheel> wheels_;
  std::vector<double> static_loads_;
  Index n_dofs_ = 0;
};

/// When a member of length `length` [m] (front to last axle) moving as `motion` has its first
/// wheel on [0, L], and its last wheel leaves it [s]: forward it enters when the front axle
/// reaches 0 and leaves when it reaches L + length; backward, when it reaches L and −length.
double member_entry_time(const VehicleMotion& motion, double length, double bridge_length);
double member_exit_time(const VehicleMotion& motion, double length, double bridge_length);

}  // namespace vbi
