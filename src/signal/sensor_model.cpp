#include "vbi/signal/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

namespace {

constexpr double pi = 3.14159265358979323846;

/// Relative tolerance on rates and spans, and index-space tolerance on sample positions: a
/// sensor rate computed as 1/dt is the input rate, and t_k that "is" an input sample uses it.
constexpr double tolerance = 1e-9;

/// Length of the odd extension at each end, in units of fs / f_c samples (the filter's time
/// scale): long enough for the start-up transient to die out (the slowest pole decays as
/// exp(-2π sin(π/8) f_c t), by e^-7 over 3 fs / f_c samples) before the record begins; and at
/// least scipy.signal.sosfiltfilt's default for two sections, 3 × (2 × 2 + 1) = 15 samples, which
/// alone, not scaled with f_c, would leave 8 % of a sine's amplitude at the ends for a sine at
/// f_c / 10 with f_c = fs / 50 (0.26 % with this length), and move a straight line by up to
/// 0.34 slope / f_c at f_c = fs / 200 (10⁻⁴ with this length).
constexpr double pad_time_scales = 3.0;
constexpr std::size_t min_pad_length = 15;

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

/// Transposed direct form II of one section (as scipy.signal.sosfilt), with the state it has
/// after a constant input u for ever: z2 = (b2 - a2) u, z1 = (b1 - a1) u + z2, so that the
/// output is (b0 + b1 + b2 - a1 - a2) u = u (DC gain 1) from the first sample.
class Section {
 public:
  Section(const Biquad& c, double u)
      : c_(c), z1_((c.b1 - c.a1 + c.b2 - c.a2) * u), z2_((c.b2 - c.a2) * u) {}
  double operator()(double x) {
    const double y = c_.b0 * x + z1_;
    z1_ = c_.b1 * x - c_.a1 * y + z2_;
    z2_ = c_.b2 * x - c_.a2 * y;
    return y;
  }

 private:
  Biquad c_;
  double z1_, z2_;
};

/// One pass of both sections over [first, last) in the direction of `step`, in place, each
/// section starting from its steady state for the first value it sees (the cascade's DC gain
/// being 1, that is *first for both).
template <class Iterator>
void filter_pass(const std::array<Biquad, 2>& sections, Iterator first, Iterator last) {
  Section s0(sections[0], *first), s1(sections[1], *first);
  for (; first != last; ++first) *first = s1(s0(*first));
}

void check_noise(const SensorSpec& spec) {
  if (!std::isfinite(spec.noise_rms) || spec.noise_rms < 0.0)
    throw PreconditionError("SensorSpec", format_number(spec.noise_rms),
                            "noise_rms must be >= 0 and finite");
  if (!std::isfinite(spec.noise_density) || spec.noise_density < 0.0)
    throw PreconditionError("SensorSpec", format_number(spec.noise_density),
                            "noise_density must be >= 0 and finite");
  if (spec.noise_rms > 0.0 && spec.noise_density > 0.0)
    throw PreconditionError("SensorSpec", "",
                            "give the noise as noise_rms or as noise_density, not both");
}

}  // namespace

double SensorSpec::noise_sigma(double sample_rate_hz) const {
  check_noise(*this);
  if (noise_density == 0.0) return noise_rms;
  if (!positive_finite(sample_rate_hz))
    throw PreconditionError("SensorSpec::noise_sigma", format_number(sample_rate_hz),
                            "the sample rate must be > 0 and finite [Hz]");
  // White noise of variance σ² sampled at fs spreads its power evenly over [0, fs/2]: the
  // one-sided density is σ² / (fs/2), which is D² for σ = D √(fs/2).
  return noise_density * std::sqrt(0.5 * sample_rate_hz);
}

void validate(const SensorSpec& spec, double input_rate_hz) {
  check_noise(spec);
  if (!positive_finite(input_rate_hz))
    throw PreconditionError("SensorSpec", format_number(input_rate_hz),
                            "the input sample rate must be > 0 and finite [Hz]");
  if (spec.sampling_rate_hz != 0.0 && !(positive_finite(spec.sampling_rate_hz) &&
                                        spec.sampling_rate_hz <= input_rate_hz * (1.0 + tolerance)))
    throw PreconditionError("SensorSpec", format_number(spec.sampling_rate_hz),
                            "sampling_rate_hz must be 0 (the input rate) or in (0, " +
                                format_number(input_rate_hz) + "], the input rate [Hz]");
  if (spec.anti_alias_hz != 0.0 &&
      !(positive_finite(spec.anti_alias_hz) && spec.anti_alias_hz < 0.5 * input_rate_hz))
    throw PreconditionError("SensorSpec", format_number(spec.anti_alias_hz),
                            "anti_alias_hz must be 0 (no filter) or in (0, " +
                                format_number(0.5 * input_rate_hz) +
                                "), below the input's Nyquist frequency [Hz]");
}

std::array<Biquad, 2> butterworth_lowpass4(double sample_rate_hz, double cutoff_hz) {
  if (!positive_finite(sample_rate_hz))
    throw PreconditionError("butterworth_lowpass4", format_number(sample_rate_hz),
                            "the sample rate must be > 0 and finite [Hz]");
  if (!(positive_finite(cutoff_hz) && cutoff_hz < 0.5 * sample_rate_hz))
    throw PreconditionError("butterworth_lowpass4", format_number(cutoff_hz),
                            "the cutoff must be in (0, " + format_number(0.5 * sample_rate_hz) +
                                "), below the Nyquist frequency [Hz]");
  const double k = std::tan(pi * cutoff_hz / sample_rate_hz);
  std::array<Biquad, 2> sections;
  for (int j = 0; j < 2; ++j) {
    // Prototype section 1 / (s² + s/Q + 1), 1/Q = 2 sin θ; s = (1/K)(1 - z⁻¹)/(1 + z⁻¹) times
    // K² (1 + z⁻¹)² gives the denominator (1 + K/Q + K²) + 2 (K² - 1) z⁻¹ + (1 - K/Q + K²) z⁻².
    const double inverse_q = 2.0 * std::sin(pi * (2 * j + 1) / 8.0);
    const double a0 = 1.0 + k * inverse_q + k * k;
    Biquad& s = sections[j];
    s.a1 = 2.0 * (k * k - 1.0) / a0;
    s.a2 = (1.0 - k * inverse_q + k * k) / a0;
    // Exactly K²/a0 (1, 2, 1) in exact arithmetic; from the rounded a's so that the DC gain
    // (b0 + b1 + b2) / (1 + a1 + a2) is 1 to rounding whatever K.
    s.b0 = (1.0 + s.a1 + s.a2) / 4.0;
    s.b1 = 2.0 * s.b0;
    s.b2 = s.b0;
  }
  return sections;
}

double amplitude_response(const std::array<Biquad, 2>& sections, double sample_rate_hz,
                          double frequency_hz) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * pi * frequency_hz / sample_rate_hz);
  const std::complex<double> z2 = z1 * z1;
  std::complex<double> h = 1.0;
  for (const Biquad& s : sections)
    h *= (s.b0 + s.b1 * z1 + s.b2 * z2) / (1.0 + s.a1 * z1 + s.a2 * z2);
  return std::abs(h);
}

void lowpass_zero_phase(std::vector<double>& x, double sample_rate_hz, double cutoff_hz) {
  const std::array<Biquad, 2> sections = butterworth_lowpass4(sample_rate_hz, cutoff_hz);
  const std::size_t n = x.size();
  if (n < 2) return;
  const std::size_t wanted =
      std::max(min_pad_length,
               static_cast<std::size_t>(std::ceil(pad_time_scales * sample_rate_hz / cutoff_hz)));
  const std::size_t pad = std::min(wanted, n - 1);
  std::vector<double> extended(n + 2 * pad);
  for (std::size_t j = 1; j <= pad; ++j) {
    extended[pad - j] = 2.0 * x.front() - x[j];
    extended[pad + n - 1 + j] = 2.0 * x.back() - x[n - 1 - j];
  }
  std::copy(x.begin(), x.end(), extended.begin() + static_cast<std::ptrdiff_t>(pad));
  filter_pass(sections, extended.begin(), extended.end());
  filter_pass(sections, extended.rbegin(), extended.rend());
  std::copy_n(extended.begin() + static_cast<std::ptrdiff_t>(pad), n, x.begin());
}

std::vector<double> resample_linear(const std::vector<double>& x, double input_dt,
                                    double output_rate_hz) {
  if (x.empty()) throw PreconditionError("resample_linear", "", "the record is empty");
  if (!positive_finite(input_dt))
    throw PreconditionError("resample_linear", format_number(input_dt),
                            "the input step must be > 0 and finite [s]");
  // r = fs dt <= 1: the output step is 1/r >= 1 input steps.
  const double r = output_rate_hz * input_dt;
  if (!positive_finite(output_rate_hz) || r > 1.0 + tolerance)
    throw PreconditionError("resample_linear", format_number(output_rate_hz),
                            "the output rate must be in (0, " + format_number(1.0 / input_dt) +
                                "], the input rate [Hz]");
  const double last = static_cast<double>(x.size() - 1);  // the span in input steps
  const auto n_out = static_cast<std::size_t>(std::floor(last * r * (1.0 + tolerance))) + 1;
  std::vector<double> y(n_out);
  for (std::size_t k = 0; k < n_out; ++k) {
    // Position of t_k in input steps, k / r (a division, so no error accumulates over k).
    const double p = std::min(static_cast<double>(k) / r, last);
    double i = std::floor(p);
    double fraction = p - i;
    if (fraction > 1.0 - tolerance) {
      i += 1.0;
      fraction = 0.0;
    } else if (fraction < tolerance) {
      fraction = 0.0;
    }
    const auto j = static_cast<std::size_t>(i);
    y[k] = fraction == 0.0 ? x[j] : x[j] + fraction * (x[j + 1] - x[j]);
  }
  return y;
}

void add_white_noise(std::vector<double>& x, double sigma, NormalSource& normal) {
  if (!std::isfinite(sigma) || sigma < 0.0)
    throw PreconditionError("add_white_noise", format_number(sigma),
                            "sigma must be >= 0 and finite");
  for (double& v : x) v += sigma * normal();
}

std::vector<double> apply_sensor(const SensorSpec& spec, const std::vector<double>& x,
                                 double input_dt, NormalSource& normal) {
  if (!positive_finite(input_dt))
    throw PreconditionError("apply_sensor", format_number(input_dt),
                            "the input step must be > 0 and finite [s]");
  const double input_rate = 1.0 / input_dt;
  validate(spec, input_rate);
  std::vector<double> y = x;
  if (spec.anti_alias_hz > 0.0) lowpass_zero_phase(y, input_rate, spec.anti_alias_hz);
  double rate = input_rate;
  if (spec.sampling_rate_hz > 0.0) {
    rate = spec.sampling_rate_hz;
    if (!y.empty()) y = resample_linear(y, input_dt, rate);
  }
  const double sigma = spec.noise_sigma(rate);
  if (sigma > 0.0) add_white_noise(y, sigma, normal);
  return y;
}

}  // namespace vbi
