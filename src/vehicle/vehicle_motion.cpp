#include "vbi/vehicle/vehicle_motion.hpp"

#include <cmath>
#include <limits>

namespace vbi {

double VehicleMotion::time_at(double x) const {
  const double d = direction == Direction::forward ? x - start : start - x;  // still to drive
  if (d <= 0.0) return 0.0;
  // t0 is added only when set, so that a vehicle starting at t = 0 keeps its exact times.
  const auto after_start = [this](double tau) { return start_time != 0.0 ? start_time + tau : tau; };
  if (profile) return after_start(profile->travel_time(start, x));
  if (acceleration == 0.0) return after_start(d / speed);
  const double discriminant = speed * speed + 2.0 * acceleration * d;
  if (discriminant < 0.0) return std::numeric_limits<double>::infinity();  // stops before x
  // The smaller root of a t²/2 + v0 t − d = 0, written without cancellation for small a.
  return after_start(2.0 * d / (speed + std::sqrt(discriminant)));
}

double VehicleMotion::stop_time() const {
  return acceleration < 0.0 && !profile ? start_time + speed / -acceleration
                                        : std::numeric_limits<double>::infinity();
}

}  // namespace vbi
