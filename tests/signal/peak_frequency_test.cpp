#include "vbi/signal/peak_frequency.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <vector>

#include "../support/input_error.hpp"
#include "vbi/signal/spectrum.hpp"

namespace {

using vbi::test::throws_precondition_error;

constexpr double pi = 3.14159265358979323846;

/// Σ_j A_j sin(2π f_j i / fs + φ_j), i = 0 .. n-1.
struct Tone {
  double amplitude, frequency_hz, phase;
};
std::vector<double> tones(std::size_t n, double fs, const std::vector<Tone>& components) {
  std::vector<double> x(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (const Tone& c : components)
      x[i] +=
          c.amplitude * std::sin(2.0 * pi * c.frequency_hz * static_cast<double>(i) / fs + c.phase);
  return x;
}

vbi::Spectrum hann_periodogram(const std::vector<double>& x, double fs, std::size_t n_fft) {
  vbi::PsdOptions options;
  options.window = vbi::Window::hann;
  options.n_fft = n_fft;
  return vbi::periodogram(x, fs, options);
}

/// The worst |f̂ - f| [bins of fs/n_fft] over sines swept across one bin, 21 positions.
double worst_bias_bins(std::size_t n, double fs, std::size_t n_fft) {
  const double bin = fs / static_cast<double>(n_fft);
  double worst = 0.0;
  for (int j = 0; j <= 20; ++j) {
    const double f = 10.0 * fs / 100.0 + (j / 20.0) * bin;  // fs/10 and up
    const vbi::Spectrum s = hann_periodogram(tones(n, fs, {{1.0, f, 0.3}}), fs, n_fft);
    const vbi::SpectralPeak p = vbi::find_peak(s, 0.05 * fs, 0.15 * fs);
    REQUIRE_FALSE(p.at_edge);
    worst = std::max(worst, std::abs(p.frequency_hz - f) / bin);
  }
  return worst;
}

/// The local maxima of the density above `fraction` of the band's largest, in [f_lo, f_hi].
int count_peaks(const vbi::Spectrum& s, double f_lo, double f_hi, double fraction) {
  double top = 0.0;
  for (std::size_t k = 0; k < s.density.size(); ++k)
    if (s.frequency_hz[k] >= f_lo && s.frequency_hz[k] <= f_hi) top = std::max(top, s.density[k]);
  int count = 0;
  for (std::size_t k = 1; k + 1 < s.density.size(); ++k)
    if (s.frequency_hz[k] >= f_lo && s.frequency_hz[k] <= f_hi && s.density[k] > s.density[k - 1] &&
        s.density[k] >= s.density[k + 1] && s.density[k] > fraction * top)
      ++count;
  return count;
}

}  // namespace

TEST_CASE("find_peak is exact on a Gaussian peak", "[signal][peak]") {
  // P(f) = C exp(-(f - f0)² / (2 w²)): ln P is a parabola, so the vertex is f0 to rounding
  // (1e-9 bins) and the density C to 1e-12 relative, wherever f0 falls between the bins.
  const double df = 0.1, c = 2.5e-3, w = 0.23;
  for (const double f0 : {3.0, 3.013, 3.05, 3.0999, 4.26}) {
    vbi::Spectrum s;
    for (int k = 0; k <= 100; ++k) {
      const double f = k * df;
      s.frequency_hz.push_back(f);
      s.density.push_back(c * std::exp(-(f - f0) * (f - f0) / (2.0 * w * w)));
    }
    const vbi::SpectralPeak p = vbi::find_peak(s, 1.0, 8.0);
    INFO("f0 = " << f0);
    CHECK_FALSE(p.at_edge);
    CHECK(p.frequency_hz == Approx(f0).margin(1e-9 * df));
    CHECK(p.peak_density == Approx(c).epsilon(1e-12));
  }
}

TEST_CASE("find_peak on the Hann periodogram of a sine between bins", "[signal][peak]") {
  // A noise-free sine swept over one bin in 21 steps, 1000 samples at 100 Hz (T = 10 s, at
  // 10 Hz: 100 periods, so the negative-frequency image is far away). The worst error of the
  // Gaussian interpolation, in bins of fs / n_fft, measured: 0.016 at n_fft = N, 7.8e-4 at 4 N
  // (2e-4 of 1/T), 4.9e-5 at 16 N. Checked against 0.02, 1e-3 and 1e-4 (and the 0.05 bins asked
  // of 4 N with a wide margin).
  const std::size_t n = 1000;
  const double fs = 100.0;
  const double unpadded = worst_bias_bins(n, fs, n);
  const double padded_4 = worst_bias_bins(n, fs, 4 * n);
  const double padded_16 = worst_bias_bins(n, fs, 16 * n);
  INFO("worst bias [bins]: n_fft = N " << unpadded << ", 4 N " << padded_4 << ", 16 N "
                                       << padded_16);
  CHECK(unpadded < 0.02);
  CHECK(padded_4 < 1e-3);
  CHECK(padded_16 < 1e-4);
  // It is a bias, not rounding: without padding it is clearly there.
  CHECK(unpadded > 1e-3);
}

TEST_CASE("find_peak flags a largest bin at the band's edge", "[signal][peak]") {
  const double fs = 100.0;
  const vbi::Spectrum s = hann_periodogram(tones(1000, fs, {{1.0, 10.13, 0.3}}), fs, 4000);
  const double bin = fs / 4000.0;
  // Above the peak: the band's first bin (10.25 Hz, 1.2/T above the sine, on the main lobe's
  // falling flank) is its largest; the peak_density is that bin's.
  const vbi::SpectralPeak above = vbi::find_peak(s, 10.25, 12.0);
  CHECK(above.at_edge);
  CHECK(above.frequency_hz == Approx(10.25).margin(1e-9));
  CHECK(above.peak_density == s.density[static_cast<std::size_t>(std::lround(10.25 / bin))]);
  // Below it: the last bin, 10.05 Hz (a band end between bins, 10.06, takes the bin below).
  const vbi::SpectralPeak below = vbi::find_peak(s, 8.0, 10.06);
  CHECK(below.at_edge);
  CHECK(below.frequency_hz == Approx(10.05).margin(1e-9));
  // Around it: inside, interpolated.
  const vbi::SpectralPeak inside = vbi::find_peak(s, 10.05, 10.25);
  CHECK_FALSE(inside.at_edge);
  CHECK(inside.frequency_hz == Approx(10.13).margin(0.05 * bin));
}

TEST_CASE("find_peak ignores a larger peak outside the band", "[signal][peak]") {
  const double fs = 100.0;
  const vbi::Spectrum s =
      hann_periodogram(tones(1000, fs, {{3.0, 20.0, 0.0}, {1.0, 10.37, 1.0}}), fs, 4000);
  const double bin = fs / 4000.0;
  const vbi::SpectralPeak whole = vbi::find_peak(s, 0.0, 50.0);
  CHECK(whole.frequency_hz == Approx(20.0).margin(0.05 * bin));
  const vbi::SpectralPeak band = vbi::find_peak(s, 8.0, 13.0);
  CHECK_FALSE(band.at_edge);
  CHECK(band.frequency_hz == Approx(10.37).margin(0.05 * bin));
  CHECK(band.peak_density < 0.2 * whole.peak_density);
}

TEST_CASE("find_peak and rayleigh_resolution_hz preconditions", "[signal][peak]") {
  const double fs = 100.0;
  const vbi::Spectrum s = hann_periodogram(tones(1000, fs, {{1.0, 10.0, 0.0}}), fs, 0);
  const double nan = std::nan("");
  CHECK(throws_precondition_error([&] { vbi::find_peak(s, 12.0, 12.0); }));  // low = high
  CHECK(throws_precondition_error([&] { vbi::find_peak(s, 12.0, 8.0); }));   // low > high
  CHECK(throws_precondition_error([&] { vbi::find_peak(s, -1.0, 8.0); }));   // below f_0
  CHECK(throws_precondition_error([&] { vbi::find_peak(s, 40.0, 50.1); }));  // above Nyquist
  CHECK(throws_precondition_error([&] { vbi::find_peak(s, nan, 8.0); }));
  CHECK(throws_precondition_error([&] { vbi::find_peak(s, 10.02, 10.08); }));  // no bin (0.1 Hz)
  CHECK_FALSE(throws_precondition_error([&] { vbi::find_peak(s, 0.0, 50.0); }));
  CHECK_FALSE(throws_precondition_error([&] { vbi::find_peak(s, 10.0, 10.1); }));  // two bins
  vbi::Spectrum broken = s;
  broken.density.pop_back();
  CHECK(throws_precondition_error([&] { vbi::find_peak(broken, 8.0, 12.0); }));
  CHECK(throws_precondition_error([&] { vbi::find_peak(vbi::Spectrum{}, 8.0, 12.0); }));

  CHECK(vbi::rayleigh_resolution_hz(10.0) == 0.1);
  CHECK(vbi::rayleigh_resolution_hz(0.25) == 4.0);
  for (const double t : {0.0, -1.0, nan})
    CHECK(throws_precondition_error([&] { vbi::rayleigh_resolution_hz(t); }));
}

TEST_CASE("zero padding does not resolve peaks closer than the window allows", "[signal][peak]") {
  // T = 10 s (1/T = 0.1 Hz). Two equal sines 0.05 Hz = 0.5/T apart, in phase at the record's
  // centre (t = 5 s), show one peak, midway, however finely the spectrum is drawn (n_fft = N,
  // 4 N, 16 N): find_peak gives 10.025 Hz to 0.005 Hz, neither tone. (At other relative phases
  // the merged lobe can split into two maxima, e.g. 9.95 and 10.1 Hz near anti-phase, again at
  // neither tone.) Sines 0.4 Hz = 4/T apart (twice the Hann main lobe's half width 2/T): two
  // peaks, each found within 0.005 Hz. Peaks counted as local maxima above 10 % of the largest.
  const double fs = 100.0;
  const std::size_t n = 1000;
  const double t = static_cast<double>(n) / fs;
  CHECK(vbi::rayleigh_resolution_hz(t) == Approx(0.1).epsilon(1e-15));
  // Relative phase at t = 5 s: 2π 0.05 Hz 5 s + φ = π/2 + φ, zero for φ = -π/2.
  const std::vector<double> close = tones(n, fs, {{1.0, 10.0, 0.0}, {1.0, 10.05, -pi / 2.0}});
  const std::vector<double> apart = tones(n, fs, {{1.0, 10.0, 0.0}, {1.0, 10.4, 1.3}});
  for (const std::size_t n_fft : {n, 4 * n, 16 * n}) {
    INFO("n_fft = " << n_fft);
    const vbi::Spectrum merged = hann_periodogram(close, fs, n_fft);
    CHECK(count_peaks(merged, 9.0, 11.5, 0.1) == 1);
    CHECK(vbi::find_peak(merged, 9.0, 11.5).frequency_hz == Approx(10.025).margin(0.005));
    const vbi::Spectrum resolved = hann_periodogram(apart, fs, n_fft);
    CHECK(count_peaks(resolved, 9.0, 11.5, 0.1) == 2);
    CHECK(vbi::find_peak(resolved, 9.8, 10.2).frequency_hz == Approx(10.0).margin(0.005));
    CHECK(vbi::find_peak(resolved, 10.2, 10.6).frequency_hz == Approx(10.4).margin(0.005));
  }
}

TEST_CASE("find_interior_peak: a local maximum inside the band, never a rising flank's edge",
          "[signal][peak]") {
  // Two Gaussian peaks on a 0.25 Hz grid: a weak one at 5.6 Hz and a strong one at 9 Hz whose
  // flank rises through the band's upper edge (8.5 Hz).
  vbi::Spectrum s;
  for (int k = 0; k <= 80; ++k) {
    const double f = 0.25 * k;
    s.frequency_hz.push_back(f);
    s.density.push_back(0.01 * std::exp(-(f - 5.6) * (f - 5.6) / 0.5) +
                        std::exp(-(f - 9.0) * (f - 9.0) / 0.5));
  }
  // The largest bin of the band is its edge; the local maximum is the weak peak, refined.
  CHECK(vbi::find_peak(s, 3.0, 8.5).at_edge);
  const auto interior = vbi::find_interior_peak(s, 3.0, 8.5);
  REQUIRE(interior);
  CHECK_FALSE(interior->at_edge);
  // The Gaussian interpolation is exact for a Gaussian peak; the strong peak's tail shifts the
  // weak one by a little (the tail's slope at 5.6 Hz over the peak's curvature): < 0.01 Hz.
  CHECK(interior->frequency_hz == Approx(5.6).margin(0.01));
  // A band on the rising flank alone holds no local maximum.
  CHECK_FALSE(vbi::find_interior_peak(s, 7.0, 8.5));
  // Checked as find_peak: an inverted band is a programmer error.
  CHECK_THROWS_AS(vbi::find_interior_peak(s, 8.0, 7.0), vbi::PreconditionError);
}
