#include "vbi/signal/axle_difference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

namespace {

/// Index-space tolerance: a delay or time within this many steps of the grid is on the grid, so
/// that delay = s / v that "is" a multiple of dt is treated exactly despite rounding.
constexpr double grid_tolerance = 1e-9;

}  // namespace

std::vector<double> time_shifted_difference(const std::vector<double>& front,
                                            const std::vector<double>& rear, double dt,
                                            double delay, std::size_t i_begin, std::size_t i_end) {
  if (!std::isfinite(dt) || !(dt > 0.0)) {
    throw std::invalid_argument("time_shifted_difference: dt = " + format_number(dt) +
                                " s must be > 0");
  }
  if (!std::isfinite(delay)) {
    throw std::invalid_argument("time_shifted_difference: delay = " + format_number(delay) +
                                " s must be finite");
  }
  if (i_begin > i_end || i_end > front.size()) {
    throw std::invalid_argument("time_shifted_difference: sample range [" +
                                std::to_string(i_begin) + ", " + std::to_string(i_end) +
                                ") is not within the front record of " +
                                std::to_string(front.size()) + " samples");
  }
  if (i_begin == i_end) return {};

  // delay = (shift + fraction) dt with 0 <= fraction < 1; a fraction of 0 uses rear samples as
  // they are, so a delay that is a multiple of dt introduces no interpolation error at all.
  const double steps = delay / dt;
  double shift = std::floor(steps);
  double fraction = steps - shift;
  if (fraction < grid_tolerance) {
    fraction = 0.0;
  } else if (fraction > 1.0 - grid_tolerance) {
    shift += 1.0;
    fraction = 0.0;
  }
  // Rear indices used: i + shift and, if fraction > 0, i + shift + 1, for i in [i_begin, i_end).
  const double first = static_cast<double>(i_begin) + shift;
  const double last = static_cast<double>(i_end - 1) + shift + (fraction > 0.0 ? 1.0 : 0.0);
  if (first < 0.0 || last > static_cast<double>(rear.size()) - 1.0) {
    throw std::invalid_argument(
        "time_shifted_difference: t + delay (delay = " + format_number(delay) +
        " s) for samples [" + std::to_string(i_begin) + ", " + std::to_string(i_end) +
        ") runs outside the rear record of " + std::to_string(rear.size()) + " samples (" +
        format_number(static_cast<double>(rear.size() == 0 ? 0 : rear.size() - 1) * dt) + " s)");
  }

  std::vector<double> difference(i_end - i_begin);
  const auto offset = static_cast<long long>(shift);
  for (std::size_t i = i_begin; i < i_end; ++i) {
    const auto j = static_cast<std::size_t>(static_cast<long long>(i) + offset);
    const double rear_at = fraction == 0.0 ? rear[j] : rear[j] + fraction * (rear[j + 1] - rear[j]);
    difference[i - i_begin] = rear_at - front[i];
  }
  return difference;
}

std::pair<std::size_t, std::size_t> samples_on_interval(double t_begin, double t_end, double dt,
                                                        std::size_t n) {
  if (!std::isfinite(dt) || !(dt > 0.0)) {
    throw std::invalid_argument("samples_on_interval: dt = " + format_number(dt) +
                                " s must be > 0");
  }
  if (!std::isfinite(t_begin) || !std::isfinite(t_end) || t_end < t_begin) {
    throw std::invalid_argument("samples_on_interval: [" + format_number(t_begin) + ", " +
                                format_number(t_end) + "] s is not a finite interval");
  }
  const double first = std::max(0.0, std::ceil(t_begin / dt - grid_tolerance));
  const double last = std::floor(t_end / dt + grid_tolerance);  // inclusive
  const double count = static_cast<double>(n);
  if (last < first || first >= count) {
    const std::size_t at = first >= count ? n : static_cast<std::size_t>(first);
    return {at, at};
  }
  const auto b = static_cast<std::size_t>(first);
  const auto e = last + 1.0 >= count ? n : static_cast<std::size_t>(last) + 1;
  return {b, e};
}

}  // namespace vbi
