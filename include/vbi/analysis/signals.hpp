#pragma once
/// \file
/// Signals of a crossing for spectral analysis: a history column or the seed paper's time-shifted
/// axle difference, cut to the time the axles concerned are on the bridge, and their PSDs.
///
/// Windows (t from the history: uniform step dt from its first row, usually t = 0):
///   axle<i>_*, contact<i>_force, road<i>: while axle i is on the bridge, 0 <= x_i(t) <= L;
///   axle_difference: D(t) = a_rear(t + s/v) − a_front(t) while the FRONT axle is on the bridge
///     (the rear is then where the front was, PHYSICS.md §1.1; s = front-to-rear distance);
///   everything else (bridge_*, body_*, x_front): from the front axle entering to the rear leaving.

#include <string>
#include <vector>

#include "vbi/analysis/scenario.hpp"
#include "vbi/io/history_table.hpp"
#include "vbi/signal/spectrum.hpp"

namespace vbi {

/// Where the axles are: x_i(t) = start + v t − distance_behind_front[i].
struct CrossingGeometry {
  double speed = 20.0;                             ///< [m/s]
  double start = 0.0;                              ///< front axle at t = 0 [m]
  double bridge_length = 15.0;                     ///< [m]
  std::vector<double> distance_behind_front{0.0};  ///< [m], one per axle (moving force: {0})
};
CrossingGeometry crossing_geometry(const Scenario& scenario);

/// PSD settings (`psd.*` keys).
struct PsdSettings {
  Window window = Window::hann;
  std::size_t n_fft = 4096;         ///< zero-padded DFT length (a common grid for every signal)
  double max_frequency_hz = 60.0;   ///< psd.csv rows up to this frequency [Hz]
  double band_half_width_hz = 1.0;  ///< band power over f1 ± this [Hz]
};

/// The names a crossing of `scenario` can analyse: its history columns (except t) and, with two
/// or more axles, axle_difference.
bool is_signal_name(const std::string& name, const std::vector<std::string>& history_columns);

/// The signal `name` cut to its window (see above). Throws InputError("output.psd") for an
/// unknown name, std::invalid_argument if the window has fewer than 2 samples.
std::vector<double> extract_signal(const HistoryTable& history, const CrossingGeometry& geometry,
                                   const std::string& name, double dt);

/// The time window [s] of signal `name`.
std::pair<double, double> signal_window(const CrossingGeometry& geometry, const std::string& name);

/// Hann (or rectangular) periodograms of each signal on one zero-padded grid, as a table:
/// frequency_hz, then one column per signal, rows up to max_frequency_hz.
HistoryTable psd_table(const HistoryTable& history, const CrossingGeometry& geometry,
                       const std::vector<std::string>& signals, double dt,
                       const PsdSettings& settings);

/// Throws InputError("solver.dt") unless the sampling rate 1/dt resolves the band f1 ± hw
/// (Nyquist frequency 1/(2 dt) above f1 + hw).
void check_band_resolved(double dt, double f1_hz, const PsdSettings& settings);

/// ∫ PSD over [f1 − hw, f1 + hw] for each signal [unit²], in `signals` order.
std::vector<double> band_powers(const HistoryTable& history, const CrossingGeometry& geometry,
                                const std::vector<std::string>& signals, double dt,
                                const PsdSettings& settings, double f1_hz);

}  // namespace vbi
