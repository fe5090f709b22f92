#include "vbi/signal/spectrum.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/core/error.hpp"

namespace {

using vbi::test::input_error_key;
using vbi::test::input_error_message;
using vbi::test::throws_precondition_error;

constexpr double pi = 3.14159265358979323846;

std::vector<double> gaussian_noise(std::size_t n, double sigma, unsigned long seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = normal(engine);
  return x;
}

std::vector<double> sine(std::size_t n, double fs, double amplitude, double f,
                         double offset = 0.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = offset + amplitude * std::sin(2.0 * pi * f * static_cast<double>(i) / fs + 0.3);
  }
  return x;
}

double sum_times_df(const vbi::Spectrum& s) {
  const double df = s.frequency_hz[1] - s.frequency_hz[0];
  double sum = 0.0;
  for (const double d : s.density) sum += d * df;
  return sum;
}

double mean_square(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v * v;
  return sum / static_cast<double>(x.size());
}

}  // namespace

TEST_CASE("periodogram frequencies and bin count", "[signal][psd]") {
  const std::vector<double> x = gaussian_noise(1000, 1.0, 1);
  const vbi::Spectrum even = vbi::periodogram(x, 200.0);
  REQUIRE(even.frequency_hz.size() == 501);
  REQUIRE(even.density.size() == 501);
  CHECK(even.frequency_hz[0] == 0.0);
  CHECK(even.frequency_hz[1] == Approx(0.2).epsilon(1e-15));
  CHECK(even.frequency_hz.back() == Approx(100.0).epsilon(1e-15));  // Nyquist
  vbi::PsdOptions padded;
  padded.n_fft = 1999;  // odd: no Nyquist bin
  const vbi::Spectrum odd = vbi::periodogram(x, 200.0, padded);
  REQUIRE(odd.frequency_hz.size() == 1000);
  CHECK(odd.frequency_hz[1] == Approx(200.0 / 1999.0).epsilon(1e-15));
}

TEST_CASE("Parseval: rectangular window, no mean removal, exact", "[signal][psd]") {
  // Σ density Δf over the one-sided bins = mean(x²), to rounding (tolerance 1e-10 relative).
  vbi::PsdOptions options;
  options.window = vbi::Window::rectangular;
  options.remove_mean = false;
  for (const std::size_t n : {1000u, 999u, 1024u, 37u}) {
    std::vector<double> x = gaussian_noise(n, 2.0, n);
    for (double& v : x) v += 0.7;  // a mean, kept
    for (const std::size_t n_fft : {std::size_t{0}, n + 1, 2 * n + 3, 4 * n}) {
      options.n_fft = n_fft;
      INFO("n = " << n << ", n_fft = " << n_fft);
      CHECK(sum_times_df(vbi::periodogram(x, 50.0, options)) ==
            Approx(mean_square(x)).epsilon(1e-10));
    }
  }
}

TEST_CASE("Parseval with the Hann window: windowed power over window power", "[signal][psd]") {
  const std::vector<double> x = gaussian_noise(777, 1.0, 5);
  vbi::PsdOptions options;
  options.remove_mean = false;
  vbi::PsdEstimator estimator(x.size(), 10.0, options);
  const vbi::Spectrum& s = estimator.compute(x);
  double windowed = 0.0;
  double window_power = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * pi * static_cast<double>(i) / 777.0));
    windowed += w * w * x[i] * x[i];
    window_power += w * w;
  }
  CHECK(estimator.window_power() == Approx(window_power).epsilon(1e-12));
  CHECK(window_power == Approx(0.375 * 777.0).epsilon(1e-12));  // 3N/8 for the periodic Hann
  CHECK(sum_times_df(s) == Approx(windowed / window_power).epsilon(1e-10));
}

TEST_CASE("a pure sine peaks at its frequency", "[signal][psd]") {
  const double fs = 100.0;
  const std::size_t n = 1000;  // Δf = 0.1 Hz
  for (const vbi::Window window : {vbi::Window::rectangular, vbi::Window::hann}) {
    vbi::PsdOptions options;
    options.window = window;
    for (const double f : {12.3, 12.34, 31.77, 5.05}) {
      const vbi::Spectrum s = vbi::periodogram(sine(n, fs, 1.5, f, 3.0), fs, options);
      const auto peak = static_cast<std::size_t>(
          std::max_element(s.density.begin(), s.density.end()) - s.density.begin());
      INFO("f = " << f << ", peak at " << s.frequency_hz[peak]);
      CHECK(std::abs(s.frequency_hz[peak] - f) <= 0.5 * 0.1 + 1e-12);  // nearest bin
    }
  }
  // With zero padding the peak is found on the finer grid.
  vbi::PsdOptions padded;
  padded.n_fft = 8000;
  const vbi::Spectrum s = vbi::periodogram(sine(n, fs, 1.0, 12.34), fs, padded);
  const auto peak = static_cast<std::size_t>(std::max_element(s.density.begin(), s.density.end()) -
                                             s.density.begin());
  CHECK(std::abs(s.frequency_hz[peak] - 12.34) <= 0.5 * fs / 8000.0 + 1e-12);
}

TEST_CASE("Hann periodogram of a sine integrates to A²/2", "[signal][psd]") {
  // Tolerance 1 %: band_power over ±2 Hz (±20 bins) of the peak, on and off a bin, with an offset
  // that remove_mean takes out.
  const double fs = 100.0;
  const double amplitude = 2.5;
  for (const double f : {12.3, 12.34, 20.05}) {
    const vbi::Spectrum s = vbi::periodogram(sine(1000, fs, amplitude, f, -4.0), fs);
    INFO("f = " << f);
    CHECK(vbi::band_power(s, f - 2.0, f + 2.0) ==
          Approx(amplitude * amplitude / 2.0).epsilon(0.01));
  }
}

TEST_CASE("Welch of white noise has the level 2σ²/fs", "[signal][psd]") {
  const double sigma = 1.3;
  const double fs = 50.0;
  const std::vector<double> x = gaussian_noise(1u << 16, sigma, 11);
  const vbi::Spectrum s = vbi::welch(x, fs, 512, 0.5);
  REQUIRE(s.frequency_hz.size() == 257);
  CHECK(s.frequency_hz[1] == Approx(fs / 512.0).epsilon(1e-15));
  const double expected = 2.0 * sigma * sigma / fs;
  // ~255 segments: each bin's estimate scatters by ~1/sqrt(255·(overlap gain)) ≈ 7 %; the mean
  // over the 255 interior bins to ~0.5 %. Tolerances: mean 3 %, every bin 35 %.
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < s.density.size(); ++k) {
    mean += s.density[k];
    CHECK(s.density[k] == Approx(expected).epsilon(0.35));
  }
  mean /= static_cast<double>(s.density.size() - 2);
  CHECK(mean == Approx(expected).epsilon(0.03));
  CHECK(vbi::band_power(s, 0.0, fs / 2.0) == Approx(sigma * sigma).epsilon(0.03));

  // No overlap and zero-padded segments: the same level.
  vbi::PsdOptions padded;
  padded.n_fft = 1024;
  const vbi::Spectrum t = vbi::welch(x, fs, 512, 0.0, padded);
  REQUIRE(t.frequency_hz.size() == 513);
  CHECK(vbi::band_power(t, 1.0, 24.0) == Approx(expected * 23.0).epsilon(0.03));
}

TEST_CASE("Welch with one segment is the periodogram", "[signal][psd]") {
  const std::vector<double> x = gaussian_noise(300, 1.0, 3);
  const vbi::Spectrum a = vbi::welch(x, 7.0, 300, 0.5);
  const vbi::Spectrum b = vbi::periodogram(x, 7.0);
  CHECK(a.frequency_hz == b.frequency_hz);
  CHECK(a.density == b.density);
}

TEST_CASE("PsdEstimator equals periodogram, call after call", "[signal][psd]") {
  vbi::PsdOptions options;
  options.n_fft = 1500;
  vbi::PsdEstimator estimator(1200, 250.0, options);
  CHECK(estimator.n_samples() == 1200);
  CHECK(estimator.n_fft() == 1500);
  CHECK(estimator.sample_rate_hz() == 250.0);
  for (unsigned long seed = 1; seed <= 4; ++seed) {
    const std::vector<double> x = gaussian_noise(1200, 0.5, seed);
    const vbi::Spectrum expected = vbi::periodogram(x, 250.0, options);
    const vbi::Spectrum& got = estimator.compute(x);
    CHECK(got.frequency_hz == expected.frequency_hz);
    CHECK(got.density == expected.density);  // bit for bit
  }
  vbi::PsdEstimator moved = std::move(estimator);
  const std::vector<double> x = gaussian_noise(1200, 0.5, 9);
  CHECK(moved.compute(x).density == vbi::periodogram(x, 250.0, options).density);
  CHECK(throws_precondition_error([&] { moved.compute(gaussian_noise(1199, 1.0, 1)); }));
}

TEST_CASE("band_power: trapezoid with interpolated ends", "[signal][psd]") {
  // density = f on f = 0, 1, 2, 3, 4: piecewise linear, so the trapezoid is exact: (b² - a²)/2.
  const vbi::Spectrum s{{0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 1.0, 2.0, 3.0, 4.0}};
  CHECK(vbi::band_power(s, 0.0, 4.0) == Approx(8.0).epsilon(1e-15));
  CHECK(vbi::band_power(s, 0.5, 2.25) == Approx((2.25 * 2.25 - 0.25) / 2.0).epsilon(1e-15));
  CHECK(vbi::band_power(s, 1.2, 1.7) == Approx((1.7 * 1.7 - 1.2 * 1.2) / 2.0).epsilon(1e-14));
  CHECK(vbi::band_power(s, 3.0, 3.0) == 0.0);
  // A non-linear density: the trapezoid on the bins (not the exact integral).
  const vbi::Spectrum q{{0.0, 1.0, 2.0}, {0.0, 1.0, 4.0}};
  CHECK(vbi::band_power(q, 0.0, 2.0) == Approx(0.5 + 2.5).epsilon(1e-15));
  CHECK(throws_precondition_error([&] { vbi::band_power(s, -0.1, 2.0); }));
  CHECK(throws_precondition_error([&] { vbi::band_power(s, 1.0, 4.5); }));
  CHECK(throws_precondition_error([&] { vbi::band_power(s, 2.0, 1.0); }));
  CHECK(throws_precondition_error([&] { vbi::band_power(vbi::Spectrum{}, 0.0, 1.0); }));
}

TEST_CASE("PSD input validation", "[signal][psd]") {
  const std::vector<double> x(100, 1.0);
  CHECK(throws_precondition_error([] { vbi::periodogram({}, 10.0); }));
  CHECK(throws_precondition_error([] { vbi::periodogram({1.0}, 10.0); }));
  CHECK(throws_precondition_error([&] { vbi::periodogram(x, 0.0); }));
  CHECK(throws_precondition_error([&] { vbi::periodogram(x, -5.0); }));
  CHECK(throws_precondition_error([&] { vbi::periodogram(x, std::nan("")); }));
  vbi::PsdOptions short_fft;
  short_fft.n_fft = 99;
  CHECK(throws_precondition_error([&] { vbi::periodogram(x, 10.0, short_fft); }));
  CHECK(throws_precondition_error([&] { vbi::welch(x, 10.0, 101); }));
  CHECK(throws_precondition_error([&] { vbi::welch(x, 10.0, 1); }));
  CHECK(throws_precondition_error([&] { vbi::welch(x, 10.0, 50, 1.0); }));
  CHECK(throws_precondition_error([&] { vbi::welch(x, 10.0, 50, -0.1); }));
  CHECK(throws_precondition_error([&] { vbi::welch({}, 10.0, 50); }));
  CHECK(throws_precondition_error([&] { vbi::welch(x, 0.0, 50); }));
  CHECK(throws_precondition_error([&] { vbi::PsdEstimator(0, 10.0); }));
}
