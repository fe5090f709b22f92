#include "vbi/road/iso8608.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/core/error.hpp"
#include "vbi/signal/spectrum.hpp"

namespace {

using vbi::test::input_error_key;
using vbi::test::input_error_message;
using vbi::test::throws_precondition_error;

constexpr double pi = 3.14159265358979323846;

double mean_square(const std::vector<double>& r) {
  double sum = 0.0;
  for (const double v : r) sum += v * v;
  return sum / static_cast<double>(r.size());
}

/// docs/theory.md §5.3 steps 2–3: Welch (Hann, 2048 samples, 50 %, mean removed), then in
/// 0.05 <= n <= 2 c/m the least-squares slope of log10 G vs log10 n and the arithmetic mean of
/// G (n/n0)^2.
struct PsdFit {
  double slope;
  double level;  ///< [m^3]
};

PsdFit fit_psd(const vbi::SampledProfile& p) {
  const vbi::Spectrum s = vbi::welch(p.elevations(), 1.0 / p.dx(), 2048, 0.5);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, level = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.frequency_hz.size(); ++k) {
    const double f = s.frequency_hz[k];
    if (f < 0.05 || f > 2.0) continue;
    const double x = std::log10(f);
    const double y = std::log10(s.density[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    level += s.density[k] * (f / 0.1) * (f / 0.1);
    ++n;
  }
  return {(n * sxy - sx * sy) / (n * sxx - sx * sx), level / n};
}

vbi::Iso8608Spec class_a(double x_end, double dx, unsigned long seed) {
  vbi::Iso8608Spec spec;
  spec.psd_level = vbi::iso8608_class_level('A');
  spec.n_min = 0.01;
  spec.n_max = 4.0;
  spec.x_begin = 0.0;
  spec.x_end = x_end;
  spec.dx = dx;
  spec.seed = seed;
  return spec;
}

/// A fresh file in the temporary directory with the given content, removed on destruction.

}  // namespace

TEST_CASE("ISO 8608 class levels are the geometric means", "[road][iso8608]") {
  CHECK(vbi::iso8608_class_level('A') == Approx(16e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('B') == Approx(64e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('C') == Approx(256e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('D') == Approx(1024e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('E') == Approx(4096e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('F') == Approx(16384e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('G') == Approx(65536e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('H') == Approx(262144e-6).epsilon(1e-15));
  CHECK(vbi::iso8608_class_level('c') == vbi::iso8608_class_level('C'));
  for (const char bad : {'I', 'Z', '1', ' ', '@'}) {
    // road.class is checked where the key is read; here a bad letter is a programmer error.
    CHECK(throws_precondition_error([&] { vbi::iso8608_class_level(bad); }));
  }
}

TEST_CASE("ISO 8608 spec validation names the key", "[road][iso8608]") {
  const vbi::Iso8608Spec good = class_a(100.0, 0.05, 1);
  REQUIRE_NOTHROW(vbi::make_iso8608_profile(good));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto key_for = [&](auto change) {
    vbi::Iso8608Spec s = good;
    change(s);
    return input_error_key([&] { vbi::make_iso8608_profile(s); });
  };
  CHECK(key_for([](auto& s) { s.psd_level = 0.0; }) == "road.psd_level");
  CHECK(key_for([](auto& s) { s.psd_level = -1e-6; }) == "road.psd_level");
  CHECK(key_for([&](auto& s) { s.psd_level = nan; }) == "road.psd_level");
  // The waviness has no key (ISO 8608 fixes w = 2); the range comes from the vehicle's path.
  CHECK(throws_precondition_error([&] {
    vbi::Iso8608Spec s = good;
    s.waviness = 0.0;
    vbi::make_iso8608_profile(s);
  }));
  CHECK(key_for([](auto& s) { s.n_min = 0.0; }) == "road.n_min");
  CHECK(key_for([](auto& s) { s.n_min = -0.01; }) == "road.n_min");
  CHECK(key_for([](auto& s) { s.n_max = 0.01; }) == "road.n_max");    // = n_min
  CHECK(key_for([](auto& s) { s.n_max = 10.001; }) == "road.n_max");  // > 1/(2 dx) = 10
  CHECK(key_for([](auto& s) { s.n_min = 1.0, s.n_max = 1.001; }) == "road.n_max");  // no k in band
  CHECK(key_for([](auto& s) { s.dx = 0.0; }) == "road.dx");
  CHECK(key_for([](auto& s) { s.dx = -0.01; }) == "road.dx");
  CHECK(key_for([&](auto& s) { s.dx = nan; }) == "road.dx");
  for (const double x_begin : {good.x_end, nan}) {
    vbi::Iso8608Spec s = good;
    s.x_begin = x_begin;
    CHECK(throws_precondition_error([&] { vbi::make_iso8608_profile(s); }));
  }
  CHECK(key_for([](auto& s) { s.n_min = 1e-9; }) == "road.n_min");  // period of 2e10 samples
  // n_max at exactly the Nyquist frequency is allowed.
  vbi::Iso8608Spec nyquist = good;
  nyquist.n_max = 10.0;
  CHECK_NOTHROW(vbi::make_iso8608_profile(nyquist));
}

TEST_CASE("ISO 8608 period: a power of two covering the range and 1/n_min", "[road][iso8608]") {
  // 130 m at 1 cm: 13001 samples -> 16384 (163.84 m >= 130 m and >= 1/0.01 = 100 m).
  vbi::Iso8608Spec s = class_a(120.0, 0.01, 1);
  s.x_begin = -10.0;
  CHECK(vbi::iso8608_period_samples(s) == 16384);
  // 1000 m at 5 cm: 20001 samples -> 32768.
  CHECK(vbi::iso8608_period_samples(class_a(1000.0, 0.05, 1)) == 32768);
  // A short range is extended to 1/n_min: 15 m at 5 cm, 1/n_min = 100 m = 2000 samples -> 2048.
  CHECK(vbi::iso8608_period_samples(class_a(15.0, 0.05, 1)) == 2048);
  // The profile covers the range: first sample at x_begin, last at or just beyond x_end.
  const vbi::SampledProfile p = vbi::make_iso8608_profile(s);
  CHECK(p.x_begin() == -10.0);
  CHECK(p.dx() == 0.01);
  CHECK(p.n_samples() == 13001);
  CHECK(p.x_end() == Approx(120.0).epsilon(1e-12));
}

TEST_CASE("ISO 8608 profile is the documented cosine sum", "[road][iso8608]") {
  // The FFT evaluation against the O(N K) sum r(x) = Σ a_k cos(2π n_k x + φ_k) with the phases
  // drawn as the header documents, at x not starting at 0 (checks the x_begin phase shift).
  vbi::Iso8608Spec s = class_a(20.0, 0.05, 42);
  s.x_begin = -3.7;
  s.n_min = 0.1;
  const std::size_t n_period = vbi::iso8608_period_samples(s);
  REQUIRE(n_period == 512);
  const double period = static_cast<double>(n_period) * s.dx;  // 25.6 m
  const double dn = 1.0 / period;
  const auto k_min = static_cast<std::size_t>(std::ceil(s.n_min * period));   // 3
  const auto k_max = static_cast<std::size_t>(std::floor(s.n_max * period));  // 102
  std::vector<double> amplitude, phase, frequency;
  std::mt19937_64 engine(s.seed);
  double variance = 0.0;
  for (std::size_t k = k_min; k <= k_max; ++k) {
    const double n = static_cast<double>(k) * dn;
    const double g = s.psd_level * std::pow(n / 0.1, -2.0);
    frequency.push_back(n);
    amplitude.push_back(std::sqrt(2.0 * g * dn));
    phase.push_back(2.0 * pi * static_cast<double>(engine() >> 11) * 0x1.0p-53);
    variance += g * dn;
  }
  CHECK(vbi::iso8608_variance(s) == Approx(variance).epsilon(1e-13));

  const vbi::SampledProfile p = vbi::make_iso8608_profile(s);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.n_samples(); ++i) {
    const double x = s.x_begin + static_cast<double>(i) * s.dx;
    double r = 0.0;
    for (std::size_t j = 0; j < amplitude.size(); ++j) {
      r += amplitude[j] * std::cos(2.0 * pi * frequency[j] * x + phase[j]);
    }
    worst = std::max(worst, std::abs(p.elevations()[i] - r));
  }
  CHECK(worst < 1e-12 * std::sqrt(variance));
}

TEST_CASE("ISO 8608 profile is reproducible from its seed", "[road][iso8608]") {
  const vbi::Iso8608Spec s1 = class_a(200.0, 0.02, 7);
  const vbi::SampledProfile a = vbi::make_iso8608_profile(s1);
  const vbi::SampledProfile b = vbi::make_iso8608_profile(s1);
  CHECK(a.elevations() == b.elevations());  // bit for bit

  vbi::Iso8608Spec s2 = s1;
  s2.seed = 8;
  const vbi::SampledProfile c = vbi::make_iso8608_profile(s2);
  REQUIRE(c.n_samples() == a.n_samples());
  double difference = 0.0;
  for (std::size_t i = 0; i < a.n_samples(); ++i) {
    difference += std::pow(a.elevations()[i] - c.elevations()[i], 2);
  }
  // Independent realisations: the mean-square difference is of the order of 2 σ², not ~0.
  CHECK(difference / static_cast<double>(a.n_samples()) > 0.1 * vbi::iso8608_variance(s1));

  // The generator reused over seeds gives the same profiles as make_iso8608_profile.
  vbi::Iso8608Generator generator(s1);
  CHECK(generator.period_samples() == vbi::iso8608_period_samples(s1));
  CHECK(generator.generate(8).elevations() == c.elevations());
  CHECK(generator.generate(7).elevations() == a.elevations());

  // Pinned values: the phases come from the fully specified mt19937_64 and a fixed bit mapping,
  // so these hold on any machine and standard library (to the rounding of cos and the FFT).
  const vbi::SampledProfile pinned = vbi::make_iso8608_profile(class_a(100.0, 0.05, 1));
  CHECK(pinned.elevations()[0] == Approx(0.00067434038334591214).epsilon(1e-9));
  CHECK(pinned.elevations()[1000] == Approx(-0.003194628387663506).epsilon(1e-9));
  CHECK(pinned.elevations()[2000] == Approx(0.0041602163690433822).epsilon(1e-9));
}

TEST_CASE("ISO 8608 class A: Welch PSD slope and level (docs/theory.md §5.3)", "[road][iso8608]") {
  // 1000 m, dx = 0.05 m, band 0.01–4 c/m, three seeds. Tolerances: slope -2 ± 0.1, level
  // (arithmetic mean of G (n/n0)^2 over 0.05–2 c/m) within 10 % of G_d(n0) = 16e-6 m^3.
  for (const unsigned long seed : {1ul, 2ul, 3ul}) {
    const PsdFit fit = fit_psd(vbi::make_iso8608_profile(class_a(1000.0, 0.05, seed)));
    INFO("seed " << seed << ": slope " << fit.slope << ", level " << fit.level);
    CHECK(fit.slope == Approx(-2.0).margin(0.1));
    CHECK(fit.level == Approx(16e-6).epsilon(0.10));
  }
}

TEST_CASE("ISO 8608 class A: RMS over a period equals the discrete variance and §5.2",
          "[road][iso8608]") {
  // Over exactly one period (N samples, here 32768 at 5 cm = 1638.4 m) the cosines n_k = k/L_p are
  // orthogonal, so the sample mean square is Σ G_d(n_k) Δn exactly (tolerance 1 %, met to ~1e-12).
  // A shorter window of the period is not: its RMS scatters by ±15 % over seeds for 1000 m of a
  // 1638 m period, because the few lowest-frequency cosines dominate the variance.
  const vbi::Iso8608Spec probe = class_a(1000.0, 0.05, 1);
  const std::size_t n_period = vbi::iso8608_period_samples(probe);
  for (const unsigned long seed : {1ul, 2ul, 3ul}) {
    const vbi::Iso8608Spec s = class_a(static_cast<double>(n_period - 1) * 0.05, 0.05, seed);
    REQUIRE(vbi::iso8608_period_samples(s) == n_period);
    const vbi::SampledProfile p = vbi::make_iso8608_profile(s);
    REQUIRE(p.n_samples() == n_period);
    const double variance = vbi::iso8608_variance(s);
    CHECK(mean_square(p.elevations()) == Approx(variance).epsilon(1e-10));
    // docs/theory.md §5.2: class A (16e-6), 0.01–4 c/m: RMS 3.995 mm (continuous integral); the
    // discrete spectrum starts at k/L_p = 0.0104 c/m, so ~3 % is the stated tolerance (measured
    // 0.4 %).
    CHECK(std::sqrt(mean_square(p.elevations())) == Approx(3.995e-3).epsilon(0.03));
  }
  // The continuous formula G_d(n0) n0² (1/n_min - 1/n_max) for comparison.
  CHECK(std::sqrt(16e-6 * 0.01 * (1.0 / 0.01 - 1.0 / 4.0)) == Approx(3.995e-3).epsilon(1e-3));
}

TEST_CASE("ISO 8608 ensemble variance over short profiles", "[road][iso8608]") {
  // Over random phases E[mean square] = Σ G_d(n_k) Δn for any window. 400 seeds of a 130 m road:
  // the ensemble mean must be within 3 % (measured over 8000 seeds: a sample's mean square has a
  // relative spread of 14 %, so the standard error of 400 is 0.7 %).
  vbi::Iso8608Spec s = class_a(120.0, 0.02, 0);
  s.x_begin = -10.0;
  vbi::Iso8608Generator generator(s);
  double sum = 0.0;
  const int n_seeds = 400;
  for (int seed = 1; seed <= n_seeds; ++seed) {
    sum += mean_square(generator.generate(static_cast<unsigned long>(seed)).elevations());
  }
  CHECK(sum / n_seeds == Approx(vbi::iso8608_variance(s)).epsilon(0.03));
}

TEST_CASE("ISO 8608 generation time (informative)", "[.][timing]") {
  vbi::Iso8608Spec s = class_a(120.0, 0.01, 1);
  s.x_begin = -10.0;
  const int n = 200;
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    s.seed = static_cast<unsigned long>(i);
    vbi::make_iso8608_profile(s);
  }
  auto t1 = std::chrono::steady_clock::now();
  vbi::Iso8608Generator generator(s);
  for (int i = 0; i < n; ++i) generator.generate(static_cast<unsigned long>(i));
  auto t2 = std::chrono::steady_clock::now();
  const double make_ms = std::chrono::duration<double, std::milli>(t1 - t0).count() / n;
  const double generate_ms = std::chrono::duration<double, std::milli>(t2 - t1).count() / n;
  WARN("130 m at 1 cm: make_iso8608_profile " << make_ms << " ms, Iso8608Generator::generate "
                                              << generate_ms << " ms");
}

TEST_CASE("moving average scales a sine by sin(πL/λ)/(πL/λ)", "[road]") {
  const double amplitude = 2e-3;  // [m]
  const double dx = 0.001;        // [m]
  std::vector<double> r(20001);
  for (const double wavelength : {1.0, 0.5, 2.0}) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      r[i] = amplitude * std::sin(2.0 * pi * static_cast<double>(i) * dx / wavelength);
    }
    const vbi::SampledProfile p(0.0, dx, r);
    const double footprint = 0.24;
    const vbi::SampledProfile m = vbi::moving_average(p, footprint);
    REQUIRE(m.n_samples() == p.n_samples());
    REQUIRE(m.x_begin() == p.x_begin());
    const double u = pi * footprint / wavelength;
    const double factor = std::sin(u) / u;
    double worst = 0.0;
    for (std::size_t i = 200; i + 200 < r.size(); ++i) {  // away from the cut windows at the ends
      worst = std::max(worst, std::abs(m.elevations()[i] - factor * r[i]));
    }
    INFO("wavelength " << wavelength << " m, factor " << factor);
    // The piecewise-linear interpolant's error, ~ (2π dx/λ)²/8 relative.
    CHECK(worst < 2e-5 * amplitude);
  }
}

TEST_CASE("moving average: zero footprint, constants, ends, bad footprint", "[road]") {
  const vbi::SampledProfile p(5.0, 0.1, {1.0, 2.0, 4.0, 3.0, 1.0, 0.0, 2.0});
  CHECK(vbi::moving_average(p, 0.0).elevations() == p.elevations());
  CHECK(input_error_key([&] { vbi::moving_average(p, -0.24); }) == "road.footprint");
  CHECK(input_error_key([&] { vbi::moving_average(p, std::numeric_limits<double>::infinity()); }) ==
        "road.footprint");

  const vbi::SampledProfile flat(0.0, 0.01, std::vector<double>(500, 0.003));
  const vbi::SampledProfile flat_smoothed = vbi::moving_average(flat, 0.24);
  for (const double v : flat_smoothed.elevations()) {
    CHECK(v == Approx(0.003).epsilon(1e-12));
  }
  // A footprint of one interval at an interior sample: the mean of the interpolant over
  // [x_i - dx/2, x_i + dx/2] = (r_{i-1} + 6 r_i + r_{i+1}) / 8.
  const vbi::SampledProfile m = vbi::moving_average(p, 0.1);
  CHECK(m.elevations()[2] == Approx((2.0 + 6.0 * 4.0 + 3.0) / 8.0).epsilon(1e-12));
  // At the first sample the window is cut to [x_0, x_0 + dx/2]: mean (3 r_0 + r_1) / 4.
  CHECK(m.elevations()[0] == Approx((3.0 * 1.0 + 2.0) / 4.0).epsilon(1e-12));
}
