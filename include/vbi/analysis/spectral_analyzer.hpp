#pragma once
/// \file
/// The one spectral path of vbi (`vbi run --output.psd` and every ensemble sample): Hann (or
/// rectangular) periodograms zero-padded to psd.n_fft on one frequency grid f_k = k / (n_fft dt),
/// and band powers over a band. One analyzer per thread: it keeps a PsdEstimator (FFT plan,
/// window, buffers) for each of the last few record lengths, so repeated records of a length
/// allocate nothing.

#include <cstddef>
#include <map>
#include <vector>

#include "vbi/signal/spectrum.hpp"

namespace vbi {

/// The `psd.*` settings.
struct PsdSettings {
  Window window = Window::hann;
  std::size_t n_fft = 4096;         ///< zero-padded DFT length (a common grid for every signal)
  double max_frequency_hz = 60.0;   ///< written spectra: rows up to this frequency [Hz]
  double band_half_width_hz = 1.0;  ///< band power over f1 ± this [Hz]
};

/// A frequency band [low, high] [Hz].
struct FrequencyBand {
  double low_hz = 0.0;
  double high_hz = 0.0;
};

/// f1 ± settings.band_half_width_hz.
FrequencyBand band_around(double f1_hz, const PsdSettings& settings);

class SpectralAnalyzer {
 public:
  /// Records sampled every dt [s].
  SpectralAnalyzer(const PsdSettings& settings, double dt);

  /// The periodogram of x on the grid. Throws SpecError(psd_n_fft) for a record longer than
  /// n_fft (its bins would not be the grid's). The reference is valid until the next call.
  const Spectrum& periodogram(const std::vector<double>& x);

  /// ∫ PSD over the band [unit²] (trapezoid rule, the ends interpolated).
  static double band_power(const Spectrum& spectrum, const FrequencyBand& band);

  /// The grid rows written out: f_k for k = 0 .. while f_k <= max_frequency_hz [Hz].
  const std::vector<double>& output_frequencies() const { return output_frequencies_; }

  /// Throws SpecError(solver_dt) unless the Nyquist frequency 1/(2 dt) lies above the band.
  void check_band_resolved(const FrequencyBand& band) const;

  const PsdSettings& settings() const { return settings_; }

 private:
  PsdSettings settings_;
  double dt_;
  /// Estimators by record length, at most max_cached_lengths of them (~150 kB each at n_fft =
  /// 4096): enough for every signal of a fixed-speed plan, bounded when each sample's driven speed
  /// gives new lengths.
  static constexpr std::size_t max_cached_lengths = 4;
  std::map<std::size_t, PsdEstimator> estimators_;
  std::vector<double> output_frequencies_;
};

}  // namespace vbi
