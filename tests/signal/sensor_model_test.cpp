#include "vbi/signal/sensor_model.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/core/random.hpp"
#include "vbi/signal/spectrum.hpp"

namespace {

using vbi::test::throws_precondition_error;

constexpr double pi = 3.14159265358979323846;

/// A sin(2π f i / fs + phase), i = 0 .. n-1.
std::vector<double> sine(std::size_t n, double fs, double amplitude, double f, double phase) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = amplitude * std::sin(2.0 * pi * f * static_cast<double>(i) / fs + phase);
  return x;
}

/// Gain g and phase shift φ of y against the input A sin(2π f t + phase): y ≈ A g sin(2π f t +
/// phase + φ), by projection on sin and cos over samples [begin, end), which must hold a whole
/// number of periods (then the projections are exactly orthogonal).
struct GainPhase {
  double gain;
  double phase;
};
GainPhase gain_phase(const std::vector<double>& y, std::size_t begin, std::size_t end, double fs,
                     double amplitude, double f, double phase) {
  double s = 0.0, c = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double a = 2.0 * pi * f * static_cast<double>(i) / fs + phase;
    s += y[i] * std::sin(a);
    c += y[i] * std::cos(a);
  }
  const double scale = 2.0 / (static_cast<double>(end - begin) * amplitude);
  return {std::hypot(s, c) * scale, std::atan2(c, s)};
}

/// |H|² of one pass of the bilinear Butterworth of order 4: the closed form the design promises.
double butterworth_power(double fs, double fc, double f) {
  return 1.0 / (1.0 + std::pow(std::tan(pi * f / fs) / std::tan(pi * fc / fs), 8));
}

std::vector<double> standard_normal(std::size_t n, std::uint64_t seed) {
  vbi::NormalSource normal(seed);
  std::vector<double> x(n);
  for (double& v : x) v = normal();
  return x;
}

/// Σ_i x_i y_{i+lag} over the indices where both exist.
double cross_correlation(const std::vector<double>& x, const std::vector<double>& y, long lag) {
  double sum = 0.0;
  const long n = static_cast<long>(x.size());
  for (long i = std::max(0L, -lag); i < std::min(n, n - lag); ++i)
    sum += x[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i + lag)];
  return sum;
}

long lag_of_maximum(const std::vector<double>& x, const std::vector<double>& y, long max_lag) {
  long best = -max_lag;
  for (long lag = -max_lag; lag <= max_lag; ++lag)
    if (cross_correlation(x, y, lag) > cross_correlation(x, y, best)) best = lag;
  return best;
}

}  // namespace

TEST_CASE("butterworth_lowpass4 has the bilinear Butterworth response", "[signal][sensor]") {
  // The closed form |H|² = 1 / (1 + (tan(π f/fs) / tan(π f_c/fs))^8) to 1e-10 relative (rounding
  // of the coefficients), |H(f_c)|² = 1/2 to 1e-12; DC exactly 1 (1e-12) also at a very low
  // f_c/fs = 1e-4, where the shape holds only to 1e-8: the poles sit ~K = 3e-4 from z = 1 and
  // their rounding (~1e-16) moves the response by ~1e-16/K² (measured: 4e-10 at f_c).
  for (const double fc : {0.1, 10.0, 25.0, 200.0, 450.0}) {
    const double fs = 1000.0;
    const double shape_tolerance = fc / fs < 1e-3 ? 1e-8 : 1e-10;
    INFO("f_c = " << fc);
    const auto sections = vbi::butterworth_lowpass4(fs, fc);
    CHECK(vbi::amplitude_response(sections, fs, 0.0) == Approx(1.0).epsilon(1e-12));
    const double at_cutoff = vbi::amplitude_response(sections, fs, fc);
    CHECK(at_cutoff * at_cutoff == Approx(0.5).epsilon(fc / fs < 1e-3 ? 1e-8 : 1e-12));
    for (const double ratio : {0.3, 0.7, 1.5, 3.0}) {
      const double f = ratio * fc;
      if (f >= 0.5 * fs) continue;
      const double h = vbi::amplitude_response(sections, fs, f);
      CHECK(h * h == Approx(butterworth_power(fs, fc, f)).epsilon(shape_tolerance));
    }
    CHECK(vbi::amplitude_response(sections, fs, 0.5 * fs) == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("lowpass_zero_phase keeps a constant, also at the ends", "[signal][sensor]") {
  // The steady-state start of each pass and the odd extension (a constant extended is itself):
  // every sample stays the constant to 1e-12 relative, for long and for short records.
  for (const std::size_t n : {1000u, 16u, 15u, 5u, 2u, 1u}) {
    std::vector<double> x(n, 3.7);
    vbi::lowpass_zero_phase(x, 1000.0, 20.0);
    INFO("n = " << n);
    for (const double v : x) CHECK(v == Approx(3.7).epsilon(1e-12));
  }
  std::vector<double> empty;
  vbi::lowpass_zero_phase(empty, 1000.0, 20.0);
  CHECK(empty.empty());
}

TEST_CASE("lowpass_zero_phase at the record's ends: a line and sines", "[signal][sensor]") {
  // The odd extension continues a straight line exactly, and 3 fs / f_c samples of it let the
  // start-up transient die out: x = 1 + 2 t [unit, s] is kept to tol · slope / f_c everywhere,
  // tol = 3e-4 (measured 1.0e-4 at f_c = 5, 20, 100 Hz) and 3e-3 at f_c = 400 Hz (1.7e-3; there
  // the extension is 15 samples). (scipy's fixed 15 samples leave 0.14 at f_c = 5 Hz.)
  const double fs = 1000.0;
  for (const double fc : {5.0, 20.0, 100.0, 400.0}) {
    std::vector<double> x(3000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1.0 + 2.0 * static_cast<double>(i) / fs;
    std::vector<double> y = x;
    vbi::lowpass_zero_phase(y, fs, fc);
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(y[i] - x[i]));
    INFO("f_c = " << fc << " Hz: max |error| " << worst);
    CHECK(worst <= (fc < 200.0 ? 3e-4 : 3e-3) * 2.0 / fc);
  }
  // Sines at f_c / 10 and f_c / 2 (f_c = fs / 50), 64 phases, against the ideal output |H|² x,
  // relative to the amplitude: every sample, the ends included, within 3e-3 and 0.1 (measured
  // 2.6e-3 and 7.9e-2, 7 or 8 samples from an end; scipy's 15 samples give 8.1e-2 and 0.45);
  // beyond fs / f_c = 50 samples from the ends within 5e-4 and 1e-2 (measured 3.0e-4, 8.1e-3).
  const double fc = 20.0;
  const std::size_t time_scale = 50;
  const auto sections = vbi::butterworth_lowpass4(fs, fc);
  for (const auto& [f, bound, inner_bound] :
       {std::tuple{2.0, 3e-3, 5e-4}, std::tuple{10.0, 0.1, 1e-2}}) {
    const double gain = std::pow(vbi::amplitude_response(sections, fs, f), 2);
    double worst = 0.0, worst_inside = 0.0;
    for (int p = 0; p < 64; ++p) {
      const std::vector<double> x = sine(3000, fs, 1.0, f, 2.0 * pi * p / 64.0);
      std::vector<double> y = x;
      vbi::lowpass_zero_phase(y, fs, fc);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double e = std::abs(y[i] - gain * x[i]);
        worst = std::max(worst, e);
        if (i >= time_scale && i + time_scale < x.size()) worst_inside = std::max(worst_inside, e);
      }
    }
    INFO("f = " << f << " Hz: max |error| " << worst << ", beyond fs/f_c of the ends "
                << worst_inside);
    CHECK(worst <= bound);
    CHECK(worst_inside <= inner_bound);
  }
}

TEST_CASE("lowpass_zero_phase halves a sine at the cutoff, with no phase shift",
          "[signal][sensor]") {
  // Forward and backward: |H(f_c)|² = 1/2 in amplitude, and phase 0. Measured over 12000
  // samples (300 periods) 2000 samples (50 periods, ~1300 time constants of the slowest pole)
  // away from the ends; gain to 1e-3 relative and phase to 1e-3 rad.
  const double fs = 1000.0, fc = 25.0, amplitude = 1.7, phase = 0.4;
  std::vector<double> x = sine(16000, fs, amplitude, fc, phase);
  vbi::lowpass_zero_phase(x, fs, fc);
  const GainPhase g = gain_phase(x, 2000, 14000, fs, amplitude, fc, phase);
  CHECK(g.gain == Approx(0.5).epsilon(1e-3));
  CHECK(g.phase == Approx(0.0).margin(1e-3));
  // Below the cutoff as well: f = 0.6 f_c (12000 samples = 180 periods), gain
  // 1 / (1 + (tan(π f/fs) / tan(π f_c/fs))^8) = 0.983 and phase 0.
  const double f = 15.0;
  std::vector<double> y = sine(16000, fs, amplitude, f, phase);
  vbi::lowpass_zero_phase(y, fs, fc);
  const GainPhase h = gain_phase(y, 2000, 14000, fs, amplitude, f, phase);
  CHECK(h.gain == Approx(butterworth_power(fs, fc, f)).epsilon(1e-3));
  CHECK(h.phase == Approx(0.0).margin(1e-3));
}

TEST_CASE("lowpass_zero_phase attenuates 3 f_c by 1/(1 + (f/f_c)^8)", "[signal][sensor]") {
  // At f_c / fs = 0.01 the pre-warped digital filter is 2.1 % below the analog formula
  // 1/(1 + 3^8) = 1.524e-4 (tan(3π/100) / tan(π/100) = 3.0079): the analog formula within 5 %
  // and the exact digital one, 1.492e-4, within 1e-3 relative. (The gap grows with f_c / fs:
  // 12 % at 0.025, 43 % at 0.05.)
  const double fs = 1000.0, fc = 10.0, f = 30.0, amplitude = 2.0, phase = 1.1;
  std::vector<double> x = sine(16000, fs, amplitude, f, phase);
  vbi::lowpass_zero_phase(x, fs, fc);
  const GainPhase g = gain_phase(x, 2000, 14000, fs, amplitude, f, phase);
  INFO("gain at 3 f_c = " << g.gain);
  CHECK(g.gain == Approx(1.0 / (1.0 + std::pow(3.0, 8))).epsilon(0.05));
  CHECK(g.gain == Approx(butterworth_power(fs, fc, f)).epsilon(1e-3));
  CHECK(g.phase == Approx(0.0).margin(1e-3));
}

TEST_CASE("lowpass_zero_phase is zero phase: symmetric impulse response, correlation peak at lag 0",
          "[signal][sensor]") {
  const double fs = 1000.0, fc = 50.0;
  // An impulse in the middle of a long record comes out symmetric about it, to 1e-12 of its peak.
  std::vector<double> impulse(2001, 0.0);
  impulse[1000] = 1.0;
  vbi::lowpass_zero_phase(impulse, fs, fc);
  for (std::size_t j = 1; j <= 200; ++j)
    CHECK(impulse[1000 + j] - impulse[1000 - j] == Approx(0.0).margin(1e-12 * impulse[1000]));
  CHECK(std::max_element(impulse.begin(), impulse.end()) - impulse.begin() == 1000);

  // The cross-correlation of white noise with its filtered self peaks at lag 0 (in ±50)...
  const std::vector<double> x = standard_normal(20000, 7);
  std::vector<double> y = x;
  vbi::lowpass_zero_phase(y, fs, fc);
  CHECK(lag_of_maximum(x, y, 50) == 0);
  // ... whereas after one forward pass of the same sections it lags (this check can fail).
  std::vector<double> forward = x;
  for (const vbi::Biquad& s : vbi::butterworth_lowpass4(fs, fc)) {
    double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
    for (double& v : forward) {
      const double out = s.b0 * v + s.b1 * x1 + s.b2 * x2 - s.a1 * y1 - s.a2 * y2;
      x2 = x1;
      x1 = v;
      y2 = y1;
      y1 = out;
      v = out;
    }
  }
  const long lag = lag_of_maximum(x, forward, 50);
  INFO("one forward pass: correlation peak at lag " << lag);
  CHECK(lag >= 3);
}

TEST_CASE("resample_linear: an integer rate ratio picks input samples exactly",
          "[signal][sensor]") {
  // 1000 Hz to 200 Hz: every 5th sample, bit for bit (no interpolation error at all, although
  // 1/(fs dt) = 5 is rounded); 1001 samples span 1 s, so 201 come out (both ends included).
  const double dt = 1.0 / 1000.0;
  const std::vector<double> x = sine(1001, 1000.0, 1.3, 37.0, 0.2);
  const std::vector<double> y = vbi::resample_linear(x, dt, 200.0);
  REQUIRE(y.size() == 201);
  for (std::size_t k = 0; k < y.size(); ++k) CHECK(y[k] == x[5 * k]);
  // The same rate: a copy.
  CHECK(vbi::resample_linear(x, dt, 1000.0) == x);
  // A span not a multiple of the output step: t_k <= 1.002 s, 201 samples again.
  CHECK(vbi::resample_linear(std::vector<double>(1003, 1.0), dt, 200.0).size() == 201);
  CHECK(vbi::resample_linear({4.0}, dt, 200.0) == std::vector<double>{4.0});
}

TEST_CASE("resample_linear: a sine within the linear interpolation bound A (π f dt)²/2",
          "[signal][sensor]") {
  // 1000 Hz to 173.3 Hz (t_k falls everywhere between input samples): every output sample
  // within A (π f dt)² / 2 = dt²/8 · A (2π f)² of the analytic sine (+1e-12 for rounding), and
  // the worst error above 0.9 of it (the bound is tight, not vacuous). A linear signal exactly.
  const double fs_in = 1000.0, dt = 1.0 / fs_in, fs_out = 173.3, amplitude = 1.3, phase = 0.2;
  for (const double f : {5.0, 37.0, 80.0}) {
    const std::vector<double> x = sine(20001, fs_in, amplitude, f, phase);
    const std::vector<double> y = vbi::resample_linear(x, dt, fs_out);
    REQUIRE(y.size() == static_cast<std::size_t>(std::floor(20.0 * fs_out)) + 1);
    const double bound = amplitude * std::pow(pi * f * dt, 2) / 2.0;
    double worst = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) {
      const double t = static_cast<double>(k) / fs_out;
      worst = std::max(worst, std::abs(y[k] - amplitude * std::sin(2.0 * pi * f * t + phase)));
    }
    INFO("f = " << f << " Hz: max error " << worst << ", bound " << bound);
    CHECK(worst <= bound + 1e-12);
    CHECK(worst > 0.9 * bound);
  }
  std::vector<double> line(2001);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 0.5 - 3.0 * static_cast<double>(i) * dt;
  const std::vector<double> y = vbi::resample_linear(line, dt, fs_out);
  for (std::size_t k = 0; k < y.size(); ++k)
    CHECK(y[k] == Approx(0.5 - 3.0 * static_cast<double>(k) / fs_out).margin(1e-12));
}

TEST_CASE("noise_sigma: the RMS, or the density times sqrt(fs/2)", "[signal][sensor]") {
  vbi::SensorSpec spec;
  CHECK(spec.noise_sigma(100.0) == 0.0);
  spec.noise_rms = 0.03;
  CHECK(spec.noise_sigma(100.0) == 0.03);  // independent of the rate
  CHECK(spec.noise_sigma(1000.0) == 0.03);
  spec.noise_rms = 0.0;
  spec.noise_density = 0.02;                                     // [unit/√Hz]
  CHECK(spec.noise_sigma(200.0) == Approx(0.2).epsilon(1e-15));  // 0.02 √100
  CHECK(spec.noise_sigma(800.0) == Approx(0.4).epsilon(1e-15));  // 4× the rate, 2× σ
  CHECK(spec.noise_sigma(1.0) == Approx(0.02 / std::sqrt(2.0)).epsilon(1e-15));
}

namespace {

/// Checks that x has the flat one-sided PSD level `level` [unit²/Hz]. 2^16 samples, Welch
/// segments of 512 with 50 % overlap (~255 segments): each bin scatters by ~7 %, the mean over
/// the 255 interior bins by ~0.5 % (as in spectrum_test.cpp). Tolerances: mean level 3 %, every
/// interior bin 35 %.
void check_white_level(const std::vector<double>& x, double fs, double level) {
  REQUIRE(x.size() == (1u << 16));
  const vbi::Spectrum s = vbi::welch(x, fs, 512, 0.5);
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < s.density.size(); ++k) {
    mean += s.density[k];
    CHECK(s.density[k] == Approx(level).epsilon(0.35));
  }
  mean /= static_cast<double>(s.density.size() - 2);
  INFO("fs = " << fs << " Hz: mean level " << mean << ", D² = " << level);
  CHECK(mean == Approx(level).epsilon(0.03));
}

}  // namespace

TEST_CASE("white noise of density D has the one-sided PSD D²", "[signal][sensor]") {
  const double density = 0.05;  // [unit/√Hz]
  vbi::SensorSpec spec;
  spec.noise_density = density;
  // Drawn at 200 Hz and at 1000 Hz (σ = 0.5 and 1.12): the same level D², and the variance σ²
  // (2^16 draws: scatter 0.6 %, tolerance 2 %).
  for (const double fs : {200.0, 1000.0}) {
    const double sigma = spec.noise_sigma(fs);
    std::vector<double> x(1u << 16, 0.0);
    vbi::NormalSource normal(vbi::stream_seed(3, static_cast<std::uint64_t>(fs), "sensor noise"));
    vbi::add_white_noise(x, sigma, normal);
    double variance = 0.0;
    for (const double v : x) variance += v * v;
    variance /= static_cast<double>(x.size());
    CHECK(variance == Approx(sigma * sigma).epsilon(0.02));
    check_white_level(x, fs, density * density);
  }
  // Through apply_sensor, a silent signal at 1000 Hz read by a sensor at 250 Hz: σ is that of
  // the sensor's rate, so the level is D² again.
  spec.sampling_rate_hz = 250.0;
  vbi::NormalSource normal(vbi::stream_seed(3, 1, "sensor noise"));
  const std::vector<double> y =
      vbi::apply_sensor(spec, std::vector<double>((1u << 18) - 3, 0.0), 1e-3, normal);
  check_white_level(y, 250.0, density * density);
}

TEST_CASE("apply_sensor is filter, resample and noise, in that order", "[signal][sensor]") {
  const double dt = 1e-3;
  const std::vector<double> x = standard_normal(5000, 11);
  vbi::SensorSpec spec;
  {
    vbi::NormalSource normal(1);
    CHECK(vbi::apply_sensor(spec, x, dt, normal) == x);  // the default: unchanged...
    CHECK(normal() == vbi::NormalSource(1)());           // ... and no draws
  }
  spec.anti_alias_hz = 40.0;
  spec.sampling_rate_hz = 100.0;
  spec.noise_density = 0.01;
  vbi::NormalSource normal(vbi::stream_seed(5, 2, "sensor noise"));
  const std::vector<double> y = vbi::apply_sensor(spec, x, dt, normal);
  std::vector<double> expected = x;
  vbi::lowpass_zero_phase(expected, 1000.0, 40.0);
  expected = vbi::resample_linear(expected, dt, 100.0);
  vbi::NormalSource same(vbi::stream_seed(5, 2, "sensor noise"));
  vbi::add_white_noise(expected, 0.01 * std::sqrt(50.0), same);
  REQUIRE(y.size() == 500);
  CHECK(y == expected);
  CHECK(normal() == same());  // as many draws as samples
  vbi::NormalSource unused(1);
  CHECK(vbi::apply_sensor(spec, {}, dt, unused).empty());
}

TEST_CASE("sensor model preconditions", "[signal][sensor]") {
  using vbi::SensorSpec;
  const auto spec_with = [](auto set) {
    SensorSpec s;
    set(s);
    return s;
  };
  const double nan = std::nan("");
  // Noise.
  CHECK(throws_precondition_error(
      [&] { spec_with([](SensorSpec& s) { s.noise_rms = -0.1; }).noise_sigma(100.0); }));
  CHECK(throws_precondition_error(
      [&] { spec_with([](SensorSpec& s) { s.noise_density = -0.1; }).noise_sigma(100.0); }));
  CHECK(throws_precondition_error(
      [&] { spec_with([&](SensorSpec& s) { s.noise_rms = nan; }).noise_sigma(100.0); }));
  CHECK(throws_precondition_error([&] {
    spec_with([](SensorSpec& s) {
      s.noise_rms = 0.1;
      s.noise_density = 0.1;
    }).noise_sigma(100.0);
  }));
  CHECK(throws_precondition_error(
      [&] { spec_with([](SensorSpec& s) { s.noise_density = 0.1; }).noise_sigma(0.0); }));
  CHECK_FALSE(throws_precondition_error(
      [&] { spec_with([](SensorSpec& s) { s.noise_rms = 0.1; }).noise_sigma(0.0); }));
  // Rates and cutoff against the input rate.
  CHECK_FALSE(throws_precondition_error([&] { vbi::validate(SensorSpec{}, 1000.0); }));
  CHECK(throws_precondition_error([&] { vbi::validate(SensorSpec{}, 0.0); }));
  for (const double rate : {-1.0, 1000.1, nan})
    CHECK(throws_precondition_error([&] {
      vbi::validate(spec_with([&](SensorSpec& s) { s.sampling_rate_hz = rate; }), 1000.0);
    }));
  CHECK_FALSE(throws_precondition_error([&] {
    vbi::validate(spec_with([](SensorSpec& s) { s.sampling_rate_hz = 1.0 / 1e-3; }), 1000.0);
  }));
  for (const double cutoff : {-1.0, 500.0, 600.0, nan})
    CHECK(throws_precondition_error([&] {
      vbi::validate(spec_with([&](SensorSpec& s) { s.anti_alias_hz = cutoff; }), 1000.0);
    }));
  CHECK_FALSE(throws_precondition_error(
      [&] { vbi::validate(spec_with([](SensorSpec& s) { s.anti_alias_hz = 499.0; }), 1000.0); }));
  // The steps.
  std::vector<double> x(100, 1.0);
  for (const double cutoff : {0.0, -5.0, 500.0, 700.0, nan})
    CHECK(throws_precondition_error([&] { vbi::lowpass_zero_phase(x, 1000.0, cutoff); }));
  CHECK(throws_precondition_error([&] { vbi::lowpass_zero_phase(x, 0.0, 10.0); }));
  CHECK(throws_precondition_error([&] { vbi::butterworth_lowpass4(-1000.0, 10.0); }));
  for (const double rate : {0.0, -200.0, 1000.5, nan})
    CHECK(throws_precondition_error([&] { vbi::resample_linear(x, 1e-3, rate); }));
  CHECK(throws_precondition_error([&] { vbi::resample_linear(x, 0.0, 100.0); }));
  CHECK(throws_precondition_error([&] { vbi::resample_linear({}, 1e-3, 100.0); }));
  vbi::NormalSource normal(1);
  CHECK(throws_precondition_error([&] { vbi::add_white_noise(x, -1.0, normal); }));
  CHECK(throws_precondition_error([&] { vbi::add_white_noise(x, nan, normal); }));
  CHECK(throws_precondition_error([&] {
    vbi::apply_sensor(spec_with([](SensorSpec& s) { s.sampling_rate_hz = 2000.0; }), x, 1e-3,
                      normal);
  }));
  CHECK(throws_precondition_error([&] { vbi::apply_sensor(SensorSpec{}, x, 0.0, normal); }));
}
