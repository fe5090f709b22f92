#pragma once
/// \file
/// How the vehicle (or the moving force) travels along the bridge: its front axle at
///   x(t) = x0 + v0 t + a t²/2,   v(t) = v0 + a t
/// (constant acceleration a; a < 0 brakes), or, with a speed profile v(x) (`vehicle.speed_profile`,
/// speed_profile.hpp), dx/dt = v(x) from x(0) = x0. docs/theory.md §0 (Coordinates). The speed enters the
/// equations only through the convective terms (v ∂w/∂x, v r'), which use the current v(t);
/// braking or traction forces on the deck are not modelled.

#include <memory>

#include "vbi/vehicle/speed_profile.hpp"

namespace vbi {

struct VehicleMotion {
  double speed = 20.0;        ///< v0 [m/s] at t = 0, > 0 (`vehicle.speed`)
  double start = 0.0;         ///< x0: front-axle position at t = 0 [m] (`vehicle.start`)
  double acceleration = 0.0;  ///< a [m/s²], constant; < 0 brakes (`vehicle.acceleration`)
  /// v(x) (`vehicle.speed_profile`); when set it alone gives the motion (`speed` is then v(x0),
  /// `acceleration` 0), shared by the copies.
  std::shared_ptr<const SpeedProfile> profile = nullptr;

  /// Front-axle position at t [m] (exactly x0 + v0 t at constant speed).
  double position(double t) const {
    if (profile) return profile->position(start, t);
    return acceleration == 0.0 ? start + speed * t : start + (speed + 0.5 * acceleration * t) * t;
  }
  /// Speed at t [m/s] (negative past the stop of a braking vehicle: callers stop before).
  double velocity(double t) const {
    return profile ? profile->velocity(start, t) : speed + acceleration * t;
  }
  /// Acceleration at t [m/s²].
  double acceleration_at(double t) const {
    return profile ? profile->acceleration(start, t) : acceleration;
  }
  /// The first time t ≥ 0 at which the front axle is at x [s] (0 for x ≤ x0); +infinity when a
  /// braking vehicle stops before x.
  double time_at(double x) const;
  /// The time a braking vehicle stops, v0/|a| [s]; +infinity when a ≥ 0 or with a profile.
  double stop_time() const;
};

}  // namespace vbi
