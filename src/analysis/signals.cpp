#include "vbi/analysis/signals.hpp"

#include <cmath>
#include <stdexcept>

#include "vbi/core/error.hpp"
#include "vbi/signal/axle_difference.hpp"

namespace vbi {

CrossingGeometry crossing_geometry(const Scenario& s) {
  CrossingGeometry g;
  g.speed = s.motion.speed;
  g.start = s.motion.start;
  g.bridge_length = s.beam.total_length();
  if (s.model != "moving_force") {
    g.distance_behind_front.clear();
    for (const Axle& a : s.vehicle.axles)
      g.distance_behind_front.push_back(s.vehicle.axles.front().offset - a.offset);
  }
  return g;
}

namespace {

/// Axle number (1-based) of a per-axle column name, 0 if the name is not per-axle.
int axle_of(const std::string& name) {
  for (const char* prefix : {"axle", "contact", "road"}) {
    const std::string p(prefix);
    if (name.rfind(p, 0) == 0 && name.size() > p.size() &&
        std::isdigit(static_cast<unsigned char>(name[p.size()])))
      return std::stoi(name.substr(p.size()));
  }
  return 0;
}

/// Time at which axle i is at x [s].
double time_at(const CrossingGeometry& g, std::size_t i, double x) {
  return (x + g.distance_behind_front[i] - g.start) / g.speed;
}

}  // namespace

bool is_signal_name(const std::string& name, const std::vector<std::string>& columns) {
  if (name == "t") return false;
  for (const std::string& c : columns)
    if (c == name) return true;
  if (name == "axle_difference")
    for (const std::string& c : columns)
      if (c == "axle2_acc") return true;
  return false;
}

std::pair<double, double> signal_window(const CrossingGeometry& g, const std::string& name) {
  const double L = g.bridge_length;
  const std::size_t last = g.distance_behind_front.size() - 1;
  if (name == "axle_difference") return {time_at(g, 0, 0.0), time_at(g, 0, L)};
  const int axle = axle_of(name);
  if (axle >= 1) return {time_at(g, axle - 1, 0.0), time_at(g, axle - 1, L)};
  return {time_at(g, 0, 0.0), time_at(g, last, L)};
}

std::vector<double> extract_signal(const HistoryTable& history, const CrossingGeometry& g,
                                   const std::string& name, double dt) {
  if (!is_signal_name(name, history.columns()))
    throw InputError("output.psd", name,
                     "not a signal of this crossing (a history.csv column, or axle_difference with "
                     "two or more axles)");
  const auto [t0, t1] = signal_window(g, name);
  // The history may start later than t = 0 (an ensemble keeps only the rows it analyses).
  const double t_first = history.n_rows() > 0 ? history(0, history.column_index("t")) : 0.0;
  const auto [first, last] = samples_on_interval(t0 - t_first, t1 - t_first, dt, history.n_rows());
  if (last < first + 2)
    throw std::invalid_argument("signal " + name + " has fewer than 2 samples in its window");
  if (name == "axle_difference") {
    const std::size_t rear = g.distance_behind_front.size();
    const double delay = g.distance_behind_front.back() / g.speed;
    return time_shifted_difference(history.column("axle1_acc"),
                                   history.column("axle" + std::to_string(rear) + "_acc"), dt,
                                   delay, first, last);
  }
  const std::vector<double> column = history.column(name);
  return std::vector<double>(column.begin() + static_cast<long>(first),
                             column.begin() + static_cast<long>(last));
}

HistoryTable psd_table(const HistoryTable& history, const CrossingGeometry& g,
                       const std::vector<std::string>& signals, double dt,
                       const PsdSettings& settings) {
  std::vector<std::string> columns{"frequency_hz"};
  columns.insert(columns.end(), signals.begin(), signals.end());
  std::vector<Spectrum> spectra;
  for (const std::string& name : signals) {
    const std::vector<double> x = extract_signal(history, g, name, dt);
    if (x.size() > settings.n_fft)
      throw InputError(
          "psd.n_fft", std::to_string(settings.n_fft),
          "must be at least the signal length (" + std::to_string(x.size()) + " samples)");
    spectra.push_back(periodogram(x, 1.0 / dt, PsdOptions{settings.window, settings.n_fft, true}));
  }
  const std::size_t n_bins = spectra.empty() ? 0 : spectra.front().frequency_hz.size();
  HistoryTable table(columns, n_bins);
  for (std::size_t k = 0; k < n_bins; ++k) {
    const double f = spectra.front().frequency_hz[k];
    if (f > settings.max_frequency_hz) break;
    double* row = table.append_row();
    row[0] = f;
    for (std::size_t j = 0; j < spectra.size(); ++j) row[1 + j] = spectra[j].density[k];
  }
  return table;
}

void check_band_resolved(double dt, double f1_hz, const PsdSettings& settings) {
  const double nyquist = 0.5 / dt;
  if (!(nyquist > f1_hz + settings.band_half_width_hz))
    throw InputError("solver.dt", format_number(dt),
                     "the PSD band f1 +- " + format_number(settings.band_half_width_hz) +
                         " Hz reaches " + format_number(f1_hz + settings.band_half_width_hz) +
                         " Hz, above the Nyquist frequency 1/(2 dt) = " + format_number(nyquist) +
                         " Hz");
}

std::vector<double> band_powers(const HistoryTable& history, const CrossingGeometry& g,
                                const std::vector<std::string>& signals, double dt,
                                const PsdSettings& settings, double f1_hz) {
  std::vector<double> powers;
  for (const std::string& name : signals) {
    const Spectrum s = periodogram(extract_signal(history, g, name, dt), 1.0 / dt,
                                   PsdOptions{settings.window, settings.n_fft, true});
    powers.push_back(
        band_power(s, f1_hz - settings.band_half_width_hz, f1_hz + settings.band_half_width_hz));
  }
  return powers;
}

}  // namespace vbi
