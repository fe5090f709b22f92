#include "vbi/vehicle/vehicle_motion.hpp"

#include <cmath>
#include <limits>

namespace vbi {

double VehicleMotion::time_at(double x) const {
  const double d = x - start;
  if (d <= 0.0) return 0.0;
  if (profile) return profile->travel_time(start, x);
  if (acceleration == 0.0) return d / speed;
  const double discriminant = speed * speed + 2.0 * acceleration * d;
  if (discriminant < 0.0) return std::numeric_limits<double>::infinity();  // stops before x
  // The smaller root of a t²/2 + v0 t − d = 0, written without cancellation for small a.
  return 2.0 * d / (speed + std::sqrt(discriminant));
}

double VehicleMotion::stop_time() const {
  return acceleration < 0.0 && !profile ? speed / -acceleration : std::numeric_limits<double>::infinity();
}

}  // namespace vbi
