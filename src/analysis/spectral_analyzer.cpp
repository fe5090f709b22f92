#include "vbi/analysis/spectral_analyzer.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

FrequencyBand band_around(double f1_hz, const PsdSettings& settings) {
  return {f1_hz - settings.band_half_width_hz, f1_hz + settings.band_half_width_hz};
}

SpectralAnalyzer::SpectralAnalyzer(const PsdSettings& settings, double dt)
    : settings_(settings), dt_(dt) {
  if (!(dt > 0.0)) throw PreconditionError("SpectralAnalyzer", format_number(dt), "dt must be > 0");
  if (settings.n_fft < 2)
    throw PreconditionError("SpectralAnalyzer", std::to_string(settings.n_fft), "n_fft >= 2");
  // The estimator's own grid f_k = k fs / n_fft, fs = 1/dt: the labels are the bins' frequencies.
  const double df = (1.0 / dt) / static_cast<double>(settings.n_fft);
  for (std::size_t k = 0; k <= settings.n_fft / 2; ++k) {
    const double f = static_cast<double>(k) * df;
    if (f > settings.max_frequency_hz) break;
    output_frequencies_.push_back(f);
  }
}

const Spectrum& SpectralAnalyzer::periodogram(const std::vector<double>& x) {
  if (x.size() > settings_.n_fft)
    throw SpecError("psd.n_fft", std::to_string(settings_.n_fft),
                    "must be at least the signal length (" + std::to_string(x.size()) +
                        " samples in its window)");
  auto it = estimators_.find(x.size());
  if (it == estimators_.end() && estimators_.size() >= max_cached_lengths)
    estimators_.clear();  // a speed scatter makes most lengths new: keep the memory bounded
  if (it == estimators_.end())
    it = estimators_
             .emplace(x.size(), PsdEstimator(x.size(), 1.0 / dt_,
                                             PsdOptions{settings_.window, settings_.n_fft, true}))
             .first;
  return it->second.compute(x);
}

double SpectralAnalyzer::band_power(const Spectrum& spectrum, const FrequencyBand& band) {
  return vbi::band_power(spectrum, band.low_hz, band.high_hz);
}

void SpectralAnalyzer::check_band_resolved(const FrequencyBand& band) const {
  const double nyquist = 0.5 / dt_;
  if (!(nyquist > band.high_hz))
    throw SpecError(
        "solver.dt", format_number(dt_),
        "the PSD band [" + format_number(band.low_hz) + ", " + format_number(band.high_hz) +
            "] Hz reaches above the Nyquist frequency 1/(2 dt) = " + format_number(nyquist) +
            " Hz");
}

}  // namespace vbi
