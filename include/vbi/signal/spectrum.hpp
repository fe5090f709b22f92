#pragma once
/// \file
/// One-sided power spectral density estimates (periodogram, Welch) through Eigen's FFT module.
///
/// Scaling, for a record x_0 .. x_{N-1} at sample rate fs, window w, DFT length n_fft >= N (zero
/// padded), X_k = Σ_i w_i x_i e^{-2πi k i / n_fft}:
///   density_k = c_k |X_k|² / (fs Σ_i w_i²),   f_k = k fs / n_fft,   k = 0 .. floor(n_fft/2),
/// with c_k = 2 for 0 < k < n_fft/2 (the negative frequencies folded in) and c_k = 1 at k = 0 and,
/// for even n_fft, at the Nyquist bin. Then Parseval holds exactly:
///   Σ_k density_k Δf = Σ_i (w_i x_i)² / Σ_i w_i²,   Δf = fs / n_fft,
/// the mean square of the windowed signal normalised by the window power, which for the
/// rectangular window is mean(x²). A sine of amplitude A therefore integrates to A²/2 whatever the
/// window (the peak is spread over the window's main lobe). Units: density [unit²/Hz] where unit is
/// the signal's, e.g. [(m/s²)²/Hz] for accelerations, [m²/(cycle/m)] = [m³] for a road profile
/// sampled in space (then "Hz" reads cycles/m and fs samples/m).

#include <cstddef>
#include <memory>
#include <vector>

namespace vbi {

/// A one-sided spectrum on the frequencies f_k = k Δf.
struct Spectrum {
  std::vector<double> frequency_hz;  ///< [Hz]
  std::vector<double> density;       ///< one-sided PSD [unit²/Hz]
};

/// Data window. hann is the periodic (DFT-even) Hann window w_i = 0.5 (1 - cos(2π i / N)), as in
/// scipy.signal.welch, whose equivalent noise bandwidth is exactly 1.5 bins.
enum class Window { rectangular, hann };

struct PsdOptions {
  Window window = Window::hann;
  std::size_t n_fft = 0;    ///< DFT length: 0 = the record (segment) length; larger = zero padding
  bool remove_mean = true;  ///< subtract the record's (segment's) mean before windowing
};

/// Periodogram of the whole record. Throws InputError (key "psd") for fewer than 2 samples,
/// sample_rate_hz <= 0 or not finite, or 0 < n_fft < x.size().
Spectrum periodogram(const std::vector<double>& x, double sample_rate_hz,
                     const PsdOptions& options = {});

/// Welch's averaged periodogram (Welch 1967, IEEE Trans. Audio Electroacoust. 15:70–73): segments
/// of segment_length samples, each starting segment_length - round(overlap segment_length)
/// samples after the previous one (as many as fit; the tail that does not fill a segment is not
/// used), each windowed and with its own mean removed (if options.remove_mean), densities averaged
/// arithmetically (averaging logarithms would bias the level low, docs/theory.md §5.3). Throws
/// InputError (key "psd") for segment_length < 2 or longer than the signal, overlap outside
/// [0, 1), and the cases of periodogram().
Spectrum welch(const std::vector<double>& x, double sample_rate_hz, std::size_t segment_length,
               double overlap = 0.5, const PsdOptions& options = {});

/// ∫ density df over [f_low_hz, f_high_hz] by the trapezoid rule on the spectrum's frequencies,
/// with the density interpolated linearly at the band ends [unit²]. The band must lie inside the
/// spectrum's frequency range and f_low_hz <= f_high_hz, else InputError (key "psd").
double band_power(const Spectrum& spectrum, double f_low_hz, double f_high_hz);

namespace detail {
struct PsdWorkspace;
}

/// Periodograms of many records of one length: owns the FFT object (with its twiddle tables), the
/// window and the buffers, so that after the first call it computes without allocating. One per
/// thread (it is not thread-safe). compute() gives the same numbers as periodogram() (which uses
/// one internally).
class PsdEstimator {
 public:
  /// Throws as periodogram() does for n_samples < 2, sample_rate_hz <= 0, 0 < n_fft < n_samples.
  PsdEstimator(std::size_t n_samples, double sample_rate_hz, const PsdOptions& options = {});
  ~PsdEstimator();
  PsdEstimator(PsdEstimator&&) noexcept;
  PsdEstimator& operator=(PsdEstimator&&) noexcept;
  PsdEstimator(const PsdEstimator&) = delete;
  PsdEstimator& operator=(const PsdEstimator&) = delete;

  /// Periodogram of x[0 .. n-1], n == n_samples() (else InputError, key "psd"). The reference is
  /// to the estimator's own result, valid until the next call.
  const Spectrum& compute(const double* x, std::size_t n);
  const Spectrum& compute(const std::vector<double>& x) { return compute(x.data(), x.size()); }

  std::size_t n_samples() const;
  std::size_t n_fft() const;
  double sample_rate_hz() const;  ///< [Hz]
  double window_power() const;    ///< Σ w_i² [-]

 private:
  std::unique_ptr<detail::PsdWorkspace> workspace_;
};

}  // namespace vbi
