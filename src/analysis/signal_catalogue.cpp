#include "vbi/analysis/signal_catalogue.hpp"

#include <algorithm>

#include "vbi/core/error.hpp"
#include "vbi/signal/axle_difference.hpp"

namespace vbi {

CrossingGeometry crossing_geometry(const Scenario& s) {
  CrossingGeometry g;
  g.speed = s.motion.speed;
  g.start = s.motion.start;
  g.acceleration = s.motion.acceleration;
  g.profile = s.motion.profile;
  g.bridge_length = s.beam.total_length();
  g.distance_behind_front = axle_distances_behind_front(s.load);
  for (const TrafficMember& m : s.traffic) {
    for (double d : axle_distances_behind_front(m.load)) {
      g.traffic_wheel_vehicle.push_back(static_cast<int>(g.traffic_motions.size()));
      g.traffic_wheel_behind.push_back(d);
    }
    g.traffic_motions.push_back(m.motion);
  }
  return g;
}

SignalCatalogue::SignalCatalogue(const std::vector<Probe>& probes, const VehicleSpec* vehicle) {
  int n_axles = 0;
  for (const Probe& p : probes) {
    if (p.quantity == ProbeQuantity::time) continue;
    signals_.push_back({p.name, p.unit, p.window, {p.name}});
    if (p.quantity == ProbeQuantity::dof_acceleration && p.axle >= 0 && p.vehicle == 0)
      n_axles = std::max(n_axles, p.axle + 1);  // vehicle 1's axles (the axle difference's)
  }
  if (n_axles >= 2) {
    const SignalWindow front_on_bridge{SignalWindow::Kind::axle_on_bridge, 0};
    signals_.push_back({"axle_difference",
                        "m/s^2",
                        front_on_bridge,
                        {"axle1_acc", "axle" + std::to_string(n_axles) + "_acc"},
                        SignalDefinition::Kind::axle_difference});
  }
  if (vehicle != nullptr) {
    const Vehicle v(*vehicle);
    for (int i = 0; i < v.n_axles(); ++i) {
      const std::string n = std::to_string(i + 1);
      const SignalWindow on_bridge{SignalWindow::Kind::axle_on_bridge, i};
      const Wheel& axle = v.axle(i);
      const double load = v.static_axle_loads()[static_cast<std::size_t>(i)];
      // u_c from the axle displacement, ü_c from its acceleration; both with the tyre force.
      const auto contact = [&](const char* quantity, const char* unit,
                               SignalDefinition::Kind kind) {
        signals_.push_back({"contact" + n + "_" + quantity,
                            unit,
                            on_bridge,
                            {"axle" + n + "_" + quantity, "contact" + n + "_force"},
                            kind,
                            axle.tyre_stiffness,
                            axle.tyre_damping,
                            load});
      };
      contact("disp", "m", SignalDefinition::Kind::contact_displacement);
      contact("acc", "m/s^2", SignalDefinition::Kind::contact_acceleration);
    }
  }
}

const SignalDefinition* SignalCatalogue::find(const std::string& name) const {
  for (const SignalDefinition& s : signals_)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

/// Time at which a further vehicle's wheel j (0-based over the traffic's wheels) is at x [s].
double traffic_time_at(const CrossingGeometry& g, std::size_t j, double x) {
  const VehicleMotion& m = g.traffic_motions[g.traffic_wheel_vehicle[j]];
  return m.time_at(x + m.sign() * g.traffic_wheel_behind[j]);
}

/// Time at which axle i (global wheel index) is at x [s].
double time_at(const CrossingGeometry& g, std::size_t i, double x) {
  if (i >= g.distance_behind_front.size())
    return traffic_time_at(g, i - g.distance_behind_front.size(), x);
  const double x_front = x + g.distance_behind_front[i];  // the front axle when axle i is at x
  if (g.profile) return g.profile->travel_time(g.start, x_front);  // (negative: before t = 0)
  if (g.acceleration == 0.0) return (x_front - g.start) / g.speed;
  return VehicleMotion{g.speed, g.start, g.acceleration, nullptr}.time_at(x_front);
}

/// The tyre's compression e = u_c − y_axle at every history row: k_t e + c_t ė = F − W, by the
/// trapezoid rule (exact for c_t = 0: e = (F − W)/k_t), from a quasi-static start at the first
/// row (the start-up error decays with the tyre's time constant c_t/k_t, ~1 ms for usual tyres).
std::vector<double> tyre_compression(const std::vector<double>& force, double k, double c,
                                     double load, double dt) {
  std::vector<double> e(force.size());
  if (force.empty()) return e;
  e[0] = (force[0] - load) / k;
  const double lhs = c / dt + 0.5 * k;
  const double keep = c / dt - 0.5 * k;
  for (std::size_t n = 1; n < force.size(); ++n)
    e[n] = c == 0.0 ? (force[n] - load) / k
                    : (keep * e[n - 1] + 0.5 * (force[n] + force[n - 1]) - load) / lhs;
  return e;
}

/// The contact-point response over rows [first, last): u_c = y + e, or ü_c = ÿ + ë with ë by
/// central second differences (one row beyond the window on either side where the history has
/// it, the nearest one-sided difference otherwise).
std::vector<double> contact_point_response(const HistoryTable& h, const SignalDefinition& s,
                                           double dt, std::size_t first, std::size_t last) {
  const std::vector<double> axle = h.column(s.sources[0]);
  const std::vector<double> e =
      tyre_compression(h.column(s.sources[1]), s.tyre_stiffness, s.tyre_damping, s.static_load, dt);
  std::vector<double> x(last - first);
  const std::size_t n = e.size();
  for (std::size_t i = first; i < last; ++i) {
    if (s.kind == SignalDefinition::Kind::contact_displacement) {
      x[i - first] = axle[i] + e[i];
    } else {
      const std::size_t c = std::min(std::max<std::size_t>(i, 1), n - 2);  // centre of the stencil
      x[i - first] = axle[i] + (e[c - 1] - 2.0 * e[c] + e[c + 1]) / (dt * dt);
    }
  }
  return x;
}

}  // namespace

std::pair<double, double> window_times(const CrossingGeometry& g, const SignalWindow& window) {
  const double L = g.bridge_length;
  const std::size_t n1 = g.distance_behind_front.size();
  if (window.kind == SignalWindow::Kind::axle_on_bridge) {
    const auto i = static_cast<std::size_t>(window.axle);
    if (i >= n1) {  // a further vehicle's wheel: it enters at 0 forward, at L backward
      const double t0 = time_at(g, i, 0.0), tL = time_at(g, i, L);
      return {std::min(t0, tL), std::max(t0, tL)};
    }
    return {time_at(g, i, 0.0), time_at(g, i, L)};
  }
  double first = time_at(g, 0, 0.0), last = time_at(g, n1 - 1, L);
  for (std::size_t j = 0; j < g.traffic_wheel_vehicle.size(); ++j) {
    const double t0 = traffic_time_at(g, j, 0.0), tL = traffic_time_at(g, j, L);
    first = std::min({first, t0, tL});
    last = std::max({last, t0, tL});
  }
  return {first, last};
}

std::vector<double> extract_signal(const HistoryTable& history, const CrossingGeometry& g,
                                   const SignalDefinition& signal, double dt) {
  for (const std::string& source : signal.sources)
    if (!history.has_column(source))
      throw PreconditionError("extract_signal", signal.name, "the history has no column " + source);
  const auto [t0, t1] = window_times(g, signal.window);
  const double t_first = history.n_rows() > 0 ? history(0, history.column_index("t")) : 0.0;
  const auto [first, last] = samples_on_interval(t0 - t_first, t1 - t_first, dt, history.n_rows());
  if (last < first + 2)
    throw PreconditionError("extract_signal", signal.name,
                            "fewer than 2 samples in the signal's window");
  if (signal.kind == SignalDefinition::Kind::axle_difference) {
    if (g.acceleration != 0.0)
      throw SpecError("vehicle.acceleration", format_number(g.acceleration),
                      "the signal axle_difference needs a constant speed (its delay is the axle "
                      "spacing over the speed): 0 [m/s^2]");
    if (g.profile)
      throw SpecError("vehicle.speed_profile", g.profile->source(),
                      "the signal axle_difference needs a constant speed (its delay is the axle "
                      "spacing over the speed): none");
    const double delay = g.distance_behind_front.back() / g.speed;
    return time_shifted_difference(history.column(signal.sources[0]),
                                   history.column(signal.sources[1]), dt, delay, first, last);
  }
  if (signal.kind == SignalDefinition::Kind::contact_displacement ||
      signal.kind == SignalDefinition::Kind::contact_acceleration)
    return contact_point_response(history, signal, dt, first, last);
  const std::size_t column = history.column_index(signal.sources[0]);
  std::vector<double> x(last - first);
  for (std::size_t i = first; i < last; ++i) x[i - first] = history(i, column);
  return x;
}

}  // namespace vbi
