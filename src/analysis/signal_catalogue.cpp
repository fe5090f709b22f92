#include "vbi/analysis/signal_catalogue.hpp"

#include "vbi/core/error.hpp"
#include "vbi/signal/axle_difference.hpp"

namespace vbi {

CrossingGeometry crossing_geometry(const Scenario& s) {
  CrossingGeometry g;
  g.speed = s.motion.speed;
  g.start = s.motion.start;
  g.bridge_length = s.beam.total_length();
  g.distance_behind_front = axle_distances_behind_front(s.load);
  return g;
}

SignalCatalogue::SignalCatalogue(const std::vector<Probe>& probes) {
  int n_axles = 0;
  for (const Probe& p : probes) {
    if (p.quantity == ProbeQuantity::time) continue;
    signals_.push_back({p.name, p.unit, p.window, {p.name}, false});
    if (p.quantity == ProbeQuantity::dof_acceleration && p.axle >= 0)
      n_axles = std::max(n_axles, p.axle + 1);
  }
  if (n_axles >= 2) {
    const SignalWindow front_on_bridge{SignalWindow::Kind::axle_on_bridge, 0};
    signals_.push_back({"axle_difference",
                        "m/s^2",
                        front_on_bridge,
                        {"axle1_acc", "axle" + std::to_string(n_axles) + "_acc"},
                        true});
  }
}

const SignalDefinition* SignalCatalogue::find(const std::string& name) const {
  for (const SignalDefinition& s : signals_)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

/// Time at which axle i is at x [s].
double time_at(const CrossingGeometry& g, std::size_t i, double x) {
  return (x + g.distance_behind_front[i] - g.start) / g.speed;
}

}  // namespace

std::pair<double, double> window_times(const CrossingGeometry& g, const SignalWindow& window) {
  const double L = g.bridge_length;
  if (window.kind == SignalWindow::Kind::axle_on_bridge) {
    const auto i = static_cast<std::size_t>(window.axle);
    return {time_at(g, i, 0.0), time_at(g, i, L)};
  }
  return {time_at(g, 0, 0.0), time_at(g, g.distance_behind_front.size() - 1, L)};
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
  if (signal.axle_difference) {
    const double delay = g.distance_behind_front.back() / g.speed;
    return time_shifted_difference(history.column(signal.sources[0]),
                                   history.column(signal.sources[1]), dt, delay, first, last);
  }
  const std::size_t column = history.column_index(signal.sources[0]);
  std::vector<double> x(last - first);
  for (std::size_t i = first; i < last; ++i) x[i - first] = history(i, column);
  return x;
}

}  // namespace vbi
