#pragma once
/// \file
/// What an instrument does to a simulated signal sampled at the solver step dt, in this order:
///   1. an optional anti-alias low-pass at the input rate 1/dt: a Butterworth low-pass of order 4,
///      run forward and backward (zero phase);
///   2. resampling to the sensor's rate fs <= 1/dt by linear interpolation;
///   3. white noise added at the sensor's rate.
/// The steps are also available one by one (the caller may, e.g., draw the noise itself).
/// Units: the signal's throughout ("unit" below), e.g. [m/s²] for an acceleration; times [s],
/// frequencies and rates [Hz].

#include <array>
#include <vector>

#include "vbi/core/random.hpp"

namespace vbi {

/// The instrument. The default (all zero) passes the signal through unchanged.
struct SensorSpec {
  double noise_rms = 0.0;         ///< [unit]; exclusive with noise_density
  double noise_density = 0.0;     ///< [unit/√Hz], one-sided; exclusive with noise_rms
  double sampling_rate_hz = 0.0;  ///< [Hz]; 0 = the input rate (no resampling)
  /// Cutoff of the zero-phase anti-alias filter [Hz]; 0 = no filter. To keep aliasing small it
  /// should lie below the sensor's Nyquist frequency sampling_rate_hz / 2, with margin: the
  /// filter's amplitude response is ≈ 1/(1 + (f/f_c)^8) (lowpass_zero_phase), still 0.14 at
  /// f = 1.25 f_c.
  double anti_alias_hz = 0.0;

  /// The RMS of the noise added at the sample rate `sample_rate_hz` [unit]: noise_rms, or, for a
  /// density D, σ = D √(fs/2). The noise is white and band-limited to the Nyquist frequency fs/2,
  /// so its one-sided PSD is flat at σ² / (fs/2) = D² over [0, fs/2]: a sensor of noise density D
  /// sampled faster shows a larger σ, at the same level D² in every band. Throws
  /// PreconditionError for a negative or non-finite noise_rms or noise_density, both > 0, or, with
  /// a density, sample_rate_hz <= 0 or not finite.
  double noise_sigma(double sample_rate_hz) const;
};

/// Throws PreconditionError unless the spec can be applied to a signal sampled at
/// input_rate_hz [Hz]: the noise as noise_sigma() asks; sampling_rate_hz 0 or in
/// (0, input_rate_hz] (a sensor does not sample faster than the simulation; 1e-9 relative
/// tolerance); anti_alias_hz 0 or in (0, input_rate_hz / 2).
void validate(const SensorSpec& spec, double input_rate_hz);

/// One second-order section, y_i = b0 x_i + b1 x_{i-1} + b2 x_{i-2} - a1 y_{i-1} - a2 y_{i-2},
/// i.e. H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²).
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0;
  double a1 = 0.0, a2 = 0.0;
};

/// The Butterworth low-pass of order 4 with cutoff f_c at sample rate fs, as two sections from
/// the analog prototype 1 / Π_k (s² + 2 sin θ_k s + 1), θ_k = π/8, 3π/8, by the bilinear transform
/// s = (1/K)(1 - z⁻¹)/(1 + z⁻¹) with the pre-warping K = tan(π f_c / fs), so that the digital
/// cutoff is exactly f_c. One pass has |H(f)|² = 1 / (1 + (tan(π f/fs) / K)^8): 1 at DC, 1/2 at
/// f_c, 0 at fs/2 (for f_c << fs, ≈ the analog 1 / (1 + (f/f_c)^8)). The numerators are set from
/// the rounded denominators, b0 = b2 = (1 + a1 + a2)/4, b1 = 2 b0, so that each section's DC gain
/// is 1 to rounding even at very low f_c / fs (where the rest of the response is still right
/// to ~1e-16 / K², the poles being ~K from z = 1: 1e-9 at f_c / fs = 1e-4). Throws
/// PreconditionError unless fs > 0 (finite) and 0 < f_c < fs/2.
std::array<Biquad, 2> butterworth_lowpass4(double sample_rate_hz, double cutoff_hz);

/// |H(e^{2πi f/fs})| of the sections in cascade (one pass) at frequency f [Hz] [-].
double amplitude_response(const std::array<Biquad, 2>& sections, double sample_rate_hz,
                          double frequency_hz);

/// Filters x in place with butterworth_lowpass4(sample_rate_hz, cutoff_hz), forward and then
/// backward, as scipy.signal.sosfiltfilt(sos, x, padtype='odd', padlen=L) does: x is first
/// extended at each end by odd reflection (x_{-j} = 2 x_0 - x_j, x_{n-1+j} = 2 x_{n-1} -
/// x_{n-1-j}, j = 1 .. L), each pass starts from the state the filter would have after a
/// constant input equal to the first sample it sees (sosfilt_zi), and the extension is cut off
/// afterwards. L = max(15, ceil(3 fs / f_c)), at most n - 1: three of the filter's time scales
/// fs / f_c, so that the start-up transient has died out before the record begins (scipy's
/// default L = 15, not scaled with f_c, leaves it in the record when f_c << fs).
/// The result is zero phase, with the amplitude response squared:
///   |H(f)|² = 1 / (1 + (tan(π f/fs) / tan(π f_c/fs))^8),
/// so 1 at DC, 1/2 at f_c (≈ 1 / (1 + (f/f_c)^8) for f_c << fs). A constant stays itself to
/// rounding, a straight line to ~10⁻⁴ slope / f_c (the odd extension continues both exactly;
/// what is left is the start-up transient, decayed by e^-7). Otherwise the reflection is only a
/// guess of the signal beyond the record: measured at f_c = fs / 50 over all phases, relative to
/// the amplitude, a sine at f_c / 10 is within 2.6·10⁻³ of the ideal output |H|² x everywhere
/// and 3·10⁻⁴ beyond fs / f_c samples from the ends; a sine at f_c / 2 within 7.9·10⁻² and
/// 8·10⁻³ (the worst ~8 samples from an end; 6·10⁻⁴ beyond 2 fs / f_c). Records of 0 or 1
/// samples are left as they are. Throws as butterworth_lowpass4.
void lowpass_zero_phase(std::vector<double>& x, double sample_rate_hz, double cutoff_hz);

/// Resamples x, uniform with step input_dt [s] and first sample at t = 0, to the rate fs =
/// output_rate_hz: the samples at t_k = k / fs, k = 0 .. while t_k <= (n-1) input_dt (1e-9
/// relative tolerance), by linear interpolation between the neighbouring input samples (an
/// input sample itself where t_k / input_dt is within 1e-9 of an integer, so that fs = 1/dt
/// copies x and fs = 1/(m dt) picks every m-th sample, exactly).
/// Accuracy: for a sine of amplitude A and frequency f the error is at most
///   |e| <= (dt²/8) max|x''| = A (π f dt)² / 2,
/// reached at a crest halfway between two input samples. It is small because the input is
/// oversampled: at the solver's usual dt = 1 ms it is 5·10⁻⁴ A at 10 Hz, 2·10⁻³ A at 20 Hz and
/// 1.8·10⁻² A at 60 Hz, growing as f², so only the top of the band is affected; and the
/// anti-alias filter in front removes what lies above f_c (where the error would be largest)
/// before it is interpolated. (Exact for a linear signal.)
/// Throws PreconditionError for an empty x, input_dt <= 0 or not finite, output_rate_hz <= 0,
/// not finite, or above 1/input_dt (1e-9 relative tolerance).
std::vector<double> resample_linear(const std::vector<double>& x, double input_dt,
                                    double output_rate_hz);

/// Adds σ n_i to every x_i, n_i the next draw of `normal` (x.size() draws, in order, even for
/// σ = 0, so that the stream's position does not depend on the level). Throws
/// PreconditionError for sigma < 0 or not finite.
void add_white_noise(std::vector<double>& x, double sigma, NormalSource& normal);

/// The sensor's record of x (step input_dt [s], first sample at t = 0): lowpass_zero_phase at
/// spec.anti_alias_hz (if > 0), resample_linear to spec.sampling_rate_hz (if > 0; otherwise the
/// samples stay those of the input), then, if spec.noise_sigma(rate) > 0, add_white_noise with
/// it (no draws otherwise). Sample k of the result is at t = k / rate; an empty x gives an empty
/// result. Throws PreconditionError for input_dt <= 0 or not finite, and as validate().
std::vector<double> apply_sensor(const SensorSpec& spec, const std::vector<double>& x,
                                 double input_dt, NormalSource& normal);

}  // namespace vbi
