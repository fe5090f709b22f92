#pragma once
/// \file
/// The time-shifted axle difference of the drive-by method (Keenahan et al. 2012/2014,
/// docs/theory.md §6): two axles on one track meet the same road profile `delay` = axle spacing /
/// speed apart, so subtracting the front axle's response from the rear's, shifted back by the
/// delay, removes the common road component and leaves what differs, e.g. the bridge's
/// contribution.

#include <cstddef>
#include <utility>
#include <vector>

namespace vbi {

/// D(t_i) = a_rear(t_i + delay) - a_front(t_i), t_i = i dt, for i in [i_begin, i_end).
/// front and rear are sampled at t_j = j dt (j from 0); rear is interpolated linearly at
/// t_i + delay. When delay is a multiple of dt (to 1e-9 dt) the rear samples are used as they are,
/// so the difference is exact. delay [s] may be negative (rear record leading).
/// Throws std::invalid_argument if dt <= 0 or delay is not finite, i_begin > i_end,
/// i_end > front.size(), or t_i + delay falls outside the rear record for some i.
std::vector<double> time_shifted_difference(const std::vector<double>& front,
                                            const std::vector<double>& rear, double dt,
                                            double delay, std::size_t i_begin, std::size_t i_end);

/// The index range [first, last) of the samples t_i = i dt, 0 <= i < n, with
/// t_begin <= t_i <= t_end [s] (boundaries included to 1e-9 dt, so that t = 0.3 on dt = 0.1
/// counts). Empty ranges come back as first == last. Throws std::invalid_argument if dt <= 0,
/// t_begin or t_end is not finite, or t_end < t_begin.
std::pair<std::size_t, std::size_t> samples_on_interval(double t_begin, double t_end, double dt,
                                                        std::size_t n);

}  // namespace vbi
