#pragma once
/// \file
/// How the vehicle (or the moving force) travels along the bridge: its front axle at
///   x(t) = x0 + s (v0 τ + a τ²/2),   v(t) = s (v0 + a τ),   τ = t − t0 ≥ 0
/// (constant acceleration a; a < 0 brakes; s = +1 left to right, −1 right to left; before the
/// start time t0 the vehicle stands at x0 with v = 0), or, with a speed profile v(x)
/// (`vehicle.speed_profile`, speed_profile.hpp; left to right from t0 = 0 only), dx/dt = v(x) from
/// x(0) = x0. docs/theory.md §0 (Coordinates) and §1.4 (Traffic). The speed enters the equations
/// only through the convective terms (v ∂w/∂x, v r'), which use the current signed v(t); braking or
/// traction forces on the deck are not modelled.

#include <memory>

#include "vbi/vehicle/speed_profile.hpp"

namespace vbi {

/// Which way a vehicle drives: forward = towards increasing x (left to right), backward = towards
/// decreasing x (right to left; its front axle leads, so its other axles are at larger x).
enum class Direction { forward, backward };

struct VehicleMotion {
  double speed = 20.0;        ///< v0 [m/s] at t = 0, > 0 (`vehicle.speed`)
  double start = 0.0;         ///< x0: front-axle position at t = 0 [m] (`vehicle.start`)
  double acceleration = 0.0;  ///< a [m/s²], constant; < 0 brakes (`vehicle.acceleration`)
  /// v(x) (`vehicle.speed_profile`); when set it alone gives the motion (`speed` is then v(x0),
  /// `acceleration` 0), shared by the copies.
  std::shared_ptr<const SpeedProfile> profile = nullptr;
  Direction direction = Direction::forward;  ///< (`traffic.directions`; vehicle 1: forward)
  double start_time = 0.0;  ///< t0 [s] >= 0: the vehicle stands at x0 until then (`traffic.start_times`)

  /// +1 forward, −1 backward: x grows by sign() times the distance driven.
  double sign() const { return direction == Direction::forward ? 1.0 : -1.0; }
  /// Front-axle position at t [m] (exactly x0 + v0 t at constant speed, forward from t0 = 0).
  double position(double t) const {
    if (start_time != 0.0) {
      if (t <= start_time) return start;
      t -= start_time;
    }
    if (direction == Direction::backward) return start - distance(t);
    if (profile) return profile->position(start, t);
    return acceleration == 0.0 ? start + speed * t : start + (speed + 0.5 * acceleration * t) * t;
  }
  /// Signed velocity dx/dt at t [m/s] (0 before t0; past the stop of a braking vehicle its sign
  /// turns: callers stop before).
  double velocity(double t) const {
    if (start_time != 0.0) {
      if (t < start_time) return 0.0;
      t -= start_time;
    }
    const double v = profile ? profile->velocity(start, t) : speed + acceleration * t;
    return direction == Direction::backward ? -v : v;
  }
  /// Signed acceleration d²x/dt² at t [m/s²] (0 before t0).
  double acceleration_at(double t) const {
    if (start_time != 0.0) {
      if (t < start_time) return 0.0;
      t -= start_time;
    }
    const double a = profile ? profile->acceleration(start, t) : acceleration;
    return direction == Direction::backward ? -a : a;
  }
  /// The first time t ≥ 0 at which the front axle is at x [s] (0 for x at or behind x0 in the
  /// direction of travel: x ≤ x0 forward, x ≥ x0 backward); +infinity when a braking vehicle
  /// stops before x.
  double time_at(double x) const;
  /// The time a braking vehicle stops, t0 + v0/|a| [s]; +infinity when a ≥ 0 or with a profile.
  double stop_time() const;

 private:
  /// The distance driven τ after the start, v0 τ + a τ²/2 [m] (constant acceleration).
  double distance(double tau) const {
    return acceleration == 0.0 ? speed * tau : (speed + 0.5 * acceleration * tau) * tau;
  }
};

}  // namespace vbi
