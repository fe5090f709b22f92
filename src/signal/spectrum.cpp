#include "vbi/signal/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <unsupported/Eigen/FFT>
#include <utility>

#include "vbi/core/error.hpp"

namespace vbi {

namespace detail {

/// Everything one periodogram length needs, set up once.
struct PsdWorkspace {
  std::size_t n_samples = 0;
  std::size_t n_fft = 0;
  double sample_rate_hz = 0.0;  ///< [Hz]
  PsdOptions options;
  std::vector<double> window;
  double window_power = 0.0;               ///< Σ w_i² [-]
  std::vector<double> buffer;              ///< windowed record, zero padded to n_fft
  std::vector<std::complex<double>> half;  ///< X_0 .. X_{n_fft/2}
  Eigen::FFT<double> fft;
  Spectrum result;
};

}  // namespace detail

namespace {

constexpr double pi = 3.14159265358979323846;

void check_rate(double sample_rate_hz) {
  if (!std::isfinite(sample_rate_hz) || !(sample_rate_hz > 0.0)) {
    throw PreconditionError("spectrum", format_number(sample_rate_hz),
                            "the sample rate must be > 0 [Hz]");
  }
}

void check_length(std::size_t n) {
  if (n < 2) {
    throw PreconditionError("spectrum", std::to_string(n) + " samples",
                            "a spectrum needs a signal of at least 2 samples");
  }
}

}  // namespace

PsdEstimator::PsdEstimator(std::size_t n_samples, double sample_rate_hz, const PsdOptions& options)
    : workspace_(std::make_unique<detail::PsdWorkspace>()) {
  check_length(n_samples);
  check_rate(sample_rate_hz);
  if (options.n_fft != 0 && options.n_fft < n_samples) {
    throw PreconditionError(
        "spectrum", "n_fft " + std::to_string(options.n_fft),
        "the DFT length must be 0 (the record length) or >= the record length (" +
            std::to_string(n_samples) + " samples)");
  }
  detail::PsdWorkspace& w = *workspace_;
  w.n_samples = n_samples;
  w.n_fft = options.n_fft == 0 ? n_samples : options.n_fft;
  w.sample_rate_hz = sample_rate_hz;
  w.options = options;

  w.window.assign(n_samples, 1.0);
  if (options.window == Window::hann) {
    for (std::size_t i = 0; i < n_samples; ++i) {
      w.window[i] =
          0.5 *
          (1.0 - std::cos(2.0 * pi * static_cast<double>(i) / static_cast<double>(n_samples)));
    }
  }
  w.window_power = 0.0;
  for (const double wi : w.window) w.window_power += wi * wi;

  const std::size_t n_bins = w.n_fft / 2 + 1;
  w.buffer.assign(w.n_fft, 0.0);
  w.half.assign(n_bins, std::complex<double>(0.0, 0.0));
  w.fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  // One transform now builds the FFT plan and its scratch, so that compute() never allocates.
  w.fft.fwd(w.half.data(), w.buffer.data(), static_cast<Eigen::Index>(w.n_fft));

  w.result.frequency_hz.resize(n_bins);
  w.result.density.assign(n_bins, 0.0);
  const double df = sample_rate_hz / static_cast<double>(w.n_fft);
  for (std::size_t k = 0; k < n_bins; ++k) w.result.frequency_hz[k] = static_cast<double>(k) * df;
}

PsdEstimator::~PsdEstimator() = default;
PsdEstimator::PsdEstimator(PsdEstimator&&) noexcept = default;
PsdEstimator& PsdEstimator::operator=(PsdEstimator&&) noexcept = default;

std::size_t PsdEstimator::n_samples() const { return workspace_->n_samples; }
std::size_t PsdEstimator::n_fft() const { return workspace_->n_fft; }
double PsdEstimator::sample_rate_hz() const { return workspace_->sample_rate_hz; }
double PsdEstimator::window_power() const { return workspace_->window_power; }

const Spectrum& PsdEstimator::compute(const double* x, std::size_t n) {
  detail::PsdWorkspace& w = *workspace_;
  if (n != w.n_samples) {
    throw PreconditionError(
        "PsdEstimator", std::to_string(n) + " samples",
        "this PsdEstimator was set up for records of " + std::to_string(w.n_samples) + " samples");
  }
  double mean = 0.0;
  if (w.options.remove_mean) {
    for (std::size_t i = 0; i < n; ++i) mean += x[i];
    mean /= static_cast<double>(n);
  }
  // buffer[n .. n_fft) stays zero from the constructor: the zero padding.
  for (std::size_t i = 0; i < n; ++i) w.buffer[i] = (x[i] - mean) * w.window[i];
  w.fft.fwd(w.half.data(), w.buffer.data(), static_cast<Eigen::Index>(w.n_fft));

  const double scale = 1.0 / (w.sample_rate_hz * w.window_power);
  const std::size_t n_bins = w.half.size();
  for (std::size_t k = 0; k < n_bins; ++k) {
    // Fold the negative frequencies in: every bin but DC and (even n_fft) Nyquist has a mirror.
    const bool has_mirror = k != 0 && 2 * k != w.n_fft;
    w.result.density[k] = (has_mirror ? 2.0 : 1.0) * scale * std::norm(w.half[k]);
  }
  return w.result;
}

Spectrum periodogram(const std::vector<double>& x, double sample_rate_hz,
                     const PsdOptions& options) {
  PsdEstimator estimator(x.size(), sample_rate_hz, options);
  return estimator.compute(x);
}

Spectrum welch(const std::vector<double>& x, double sample_rate_hz, std::size_t segment_length,
               double overlap, const PsdOptions& options) {
  check_length(x.size());
  check_rate(sample_rate_hz);
  if (segment_length < 2 || segment_length > x.size()) {
    throw PreconditionError("spectrum", "segment_length " + std::to_string(segment_length),
                            "a Welch segment must have from 2 samples up to the signal length (" +
                                std::to_string(x.size()) + " samples)");
  }
  if (!(overlap >= 0.0 && overlap < 1.0)) {
    throw PreconditionError("spectrum", "overlap " + format_number(overlap),
                            "the Welch overlap must be in [0, 1)");
  }
  const auto n_overlap =
      static_cast<std::size_t>(std::lround(overlap * static_cast<double>(segment_length)));
  const std::size_t step = segment_length - std::min(n_overlap, segment_length - 1);
  const std::size_t n_segments = (x.size() - segment_length) / step + 1;

  PsdEstimator estimator(segment_length, sample_rate_hz, options);
  Spectrum average;
  for (std::size_t s = 0; s < n_segments; ++s) {
    const Spectrum& segment = estimator.compute(x.data() + s * step, segment_length);
    if (s == 0) {
      average = segment;
    } else {
      for (std::size_t k = 0; k < average.density.size(); ++k) {
        average.density[k] += segment.density[k];
      }
    }
  }
  for (double& d : average.density) d /= static_cast<double>(n_segments);
  return average;
}

double band_power(const Spectrum& spectrum, double f_low_hz, double f_high_hz) {
  const std::vector<double>& f = spectrum.frequency_hz;
  const std::vector<double>& d = spectrum.density;
  if (f.size() < 2 || d.size() != f.size()) {
    throw PreconditionError(
        "spectrum", std::to_string(f.size()) + " frequencies",
        "band_power needs a spectrum of at least 2 bins with one density a bin");
  }
  // Slack of a millionth of a bin so that e.g. the Nyquist frequency computed by the caller counts.
  const double slack = 1e-6 * (f[1] - f[0]);
  if (!(f_low_hz <= f_high_hz) || f_low_hz < f.front() - slack || f_high_hz > f.back() + slack) {
    throw PreconditionError(
        "spectrum", "[" + format_number(f_low_hz) + ", " + format_number(f_high_hz) + "] Hz",
        "the band must satisfy f_low <= f_high and lie within the spectrum's [" +
            format_number(f.front()) + ", " + format_number(f.back()) + "] Hz");
  }
  double power = 0.0;
  for (std::size_t j = 0; j + 1 < f.size(); ++j) {
    const double a = std::max(f[j], f_low_hz);
    const double b = std::min(f[j + 1], f_high_hz);
    if (!(b > a)) continue;
    const double slope = (d[j + 1] - d[j]) / (f[j + 1] - f[j]);
    const double da = d[j] + slope * (a - f[j]);
    const double db = d[j] + slope * (b - f[j]);
    power += 0.5 * (da + db) * (b - a);
  }
  return power;
}

}  // namespace vbi
