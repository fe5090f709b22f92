#include "vbi/signal/peak_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "vbi/core/error.hpp"

namespace vbi {

namespace {

/// In bins: a band end within this of a bin includes it (f_k = k fs / n_fft is rounded), and
/// the band may reach this far beyond the first and last bins.
constexpr double bin_tolerance = 1e-9;

/// The bins first .. last (inclusive) of `spectrum` that lie in [f_low_hz, f_high_hz], after the
/// checks of find_peak (`caller` names the function in a PreconditionError).
std::pair<std::size_t, std::size_t> band_bins(const Spectrum& spectrum, double f_low_hz,
                                              double f_high_hz, const char* caller) {
  const std::vector<double>& f = spectrum.frequency_hz;
  const std::vector<double>& p = spectrum.density;
  if (f.size() < 2 || f.size() != p.size())
    throw PreconditionError(caller, "",
                            "the spectrum needs at least 2 bins, as many densities as "
                            "frequencies (has " +
                                std::to_string(f.size()) + " and " + std::to_string(p.size()) +
                                ")");
  if (!std::isfinite(f_low_hz) || !std::isfinite(f_high_hz) || !(f_low_hz < f_high_hz))
    throw PreconditionError(caller,
                            "[" + format_number(f_low_hz) + ", " + format_number(f_high_hz) + "]",
                            "the band must be finite with low < high [Hz]");
  const double df = f[1] - f[0];
  const double slack = bin_tolerance * df;
  if (f_low_hz < f.front() - slack || f_high_hz > f.back() + slack)
    throw PreconditionError(caller,
                            "[" + format_number(f_low_hz) + ", " + format_number(f_high_hz) + "]",
                            "the band must lie inside the spectrum's [" + format_number(f.front()) +
                                ", " + format_number(f.back()) + "] Hz");
  // Uniform bins, so found by index.
  const double lo = std::ceil((f_low_hz - f.front()) / df - bin_tolerance);
  const double hi = std::floor((f_high_hz - f.front()) / df + bin_tolerance);
  const double n = static_cast<double>(f.size());
  if (hi < lo || lo >= n)
    throw PreconditionError(
        caller, "[" + format_number(f_low_hz) + ", " + format_number(f_high_hz) + "]",
        "no bin of the spectrum lies in the band (bins " + format_number(df) + " Hz apart)");
  return {static_cast<std::size_t>(std::max(lo, 0.0)),
          static_cast<std::size_t>(std::min(hi, n - 1.0))};
}

/// Bin k refined by the Gaussian interpolation of find_peak (k must have both neighbours).
SpectralPeak refined(const Spectrum& spectrum, std::size_t k) {
  const std::vector<double>& f = spectrum.frequency_hz;
  const std::vector<double>& p = spectrum.density;
  SpectralPeak peak{f[k], p[k], false};
  if (!(p[k - 1] > 0.0) || !(p[k + 1] > 0.0)) return peak;
  const double l_minus = std::log(p[k - 1]), l0 = std::log(p[k]), l_plus = std::log(p[k + 1]);
  const double curvature = l_minus - 2.0 * l0 + l_plus;  // <= 0: P_k is the largest of the three
  if (!(curvature < 0.0)) return peak;                   // a flat top: the bin is as good as any
  const double delta = 0.5 * (l_minus - l_plus) / curvature;
  peak.frequency_hz = f[k] + delta * (f[1] - f[0]);
  peak.peak_density = std::exp(l0 - 0.25 * (l_minus - l_plus) * delta);
  return peak;
}

}  // namespace

SpectralPeak find_peak(const Spectrum& spectrum, double f_low_hz, double f_high_hz) {
  const auto [first, last] = band_bins(spectrum, f_low_hz, f_high_hz, "find_peak");
  const std::vector<double>& p = spectrum.density;
  std::size_t k = first;
  for (std::size_t i = first + 1; i <= last; ++i)
    if (p[i] > p[k]) k = i;
  if (k == first || k == last) return {spectrum.frequency_hz[k], p[k], true};
  return refined(spectrum, k);
}

std::optional<SpectralPeak> find_interior_peak(const Spectrum& spectrum, double f_low_hz,
                                               double f_high_hz) {
  const auto [first, last] = band_bins(spectrum, f_low_hz, f_high_hz, "find_interior_peak");
  const std::vector<double>& p = spectrum.density;
  std::optional<std::size_t> best;
  for (std::size_t k = first + 1; k + 1 <= last; ++k)
    if (p[k] > p[k - 1] && p[k] >= p[k + 1] && (!best || p[k] > p[*best])) best = k;
  if (!best) return std::nullopt;
  return refined(spectrum, *best);
}

double rayleigh_resolution_hz(double record_duration_s) {
  if (!std::isfinite(record_duration_s) || !(record_duration_s > 0.0))
    throw PreconditionError("rayleigh_resolution_hz", format_number(record_duration_s),
                            "the record duration must be > 0 and finite [s]");
  return 1.0 / record_duration_s;
}

}  // namespace vbi
