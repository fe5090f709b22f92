#include "vbi/road/iso8608.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <memory>
#include <random>
#include <string_view>
#include <unsupported/Eigen/FFT>
#include <utility>
#include <vector>

#include "vbi/core/error.hpp"

namespace vbi {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double iso_n0 = 0.1;  ///< ISO 8608 reference spatial frequency [cycles/m]

/// Beyond this the period's buffers (a double and a complex half spectrum per sample) reach
/// gigabytes; such a request is a typo in n_min or the range rather than a real road.
constexpr std::size_t max_period_samples = std::size_t{1} << 26;

/// Number of samples x_begin + i dx, i = 0 .. n-1, whose last one reaches x_end. The tolerance
/// keeps a range that is a multiple of dx from getting an extra sample through rounding.
std::size_t samples_covering(double span, double dx) {
  const double n = std::ceil(span / dx - 1e-9) + 1.0;
  // Past 2^53 the count is not representable (a 1e308 m footprint's range came back as 1 sample);
  // any such count is past max_period_samples, which the callers refuse.
  return n < 9e15 ? static_cast<std::size_t>(n) : std::numeric_limits<std::size_t>::max();
}

void check_range(double x_begin, double x_end) {
  if (!std::isfinite(x_begin)) {
    throw PreconditionError("Iso8608Spec x_begin", format_number(x_begin),
                            "the road range must be finite [m]");
  }
  if (!std::isfinite(x_end) || !(x_end > x_begin)) {
    throw PreconditionError(
        "Iso8608Spec x_end", format_number(x_end),
        "the road range must end after it begins (x_begin = " + format_number(x_begin) + " m) [m]");
  }
}

void check_dx(double dx) {
  if (!std::isfinite(dx) || !(dx > 0.0)) {
    throw SpecError("road.dx", format_number(dx), "the sample spacing must be > 0 [m]");
  }
}

void validate(const Iso8608Spec& spec) {
  if (!std::isfinite(spec.psd_level) || !(spec.psd_level > 0.0)) {
    throw SpecError("road.psd_level", format_number(spec.psd_level),
                    "G_d(n0) must be > 0 [m^3]");
  }
  if (!std::isfinite(spec.waviness) || !(spec.waviness > 0.0)) {
    throw PreconditionError("Iso8608Spec waviness", format_number(spec.waviness),
                            "the waviness must be > 0 (ISO 8608: 2) [-]");
  }
  check_dx(spec.dx);
  if (!std::isfinite(spec.n_min) || !(spec.n_min > 0.0)) {
    throw SpecError("road.n_min", format_number(spec.n_min),
                    "the lowest spatial frequency must be > 0 [cycles/m]");
  }
  const double nyquist = 0.5 / spec.dx;
  if (!std::isfinite(spec.n_max) || !(spec.n_max > spec.n_min) ||
      spec.n_max > nyquist * (1.0 + 1e-12)) {
    throw SpecError("road.n_max", format_number(spec.n_max),
                    "the highest spatial frequency must be > n_min = " + format_number(spec.n_min) +
                        " and <= 1/(2 dx) = " + format_number(nyquist) + " [cycles/m]");
  }
  check_range(spec.x_begin, spec.x_end);
}

/// The smallest power of two >= n, or 0 when it would exceed max_period_samples.
std::size_t power_of_two_at_least(double n) {
  std::size_t p = 4;  // kissfft's fast real transform wants a multiple of 4
  while (static_cast<double>(p) < n) {
    if (p >= max_period_samples) return 0;
    p *= 2;
  }
  return p;
}

/// The wavenumber indices k_min .. k_max with n_min <= k / L_p <= n_max (see the header).
struct Band {
  std::size_t k_min;
  std::size_t k_max;
};

Band band_of(const Iso8608Spec& spec, std::size_t n_period) {
  const double period = static_cast<double>(n_period) * spec.dx;
  // The 1e-9 keeps an n_min or n_max that lands on a grid frequency inside the band.
  const double k_low = std::max(1.0, std::ceil(spec.n_min * period - 1e-9));
  const double k_high =
      std::min(static_cast<double>(n_period / 2), std::floor(spec.n_max * period + 1e-9));
  if (k_low > k_high) {
    throw SpecError("road.n_max", format_number(spec.n_max),
                    "the band [n_min, n_max] holds no frequency of the grid k / L_p (L_p = " +
                        format_number(period) + " m): widen the band [cycles/m]");
  }
  return {static_cast<std::size_t>(k_low), static_cast<std::size_t>(k_high)};
}

double psd(const Iso8608Spec& spec, double n) {
  return spec.psd_level * std::pow(n / iso_n0, -spec.waviness);
}

}  // namespace

double iso8608_class_level(char road_class) {
  const char upper = (road_class >= 'a' && road_class <= 'h')
                         ? static_cast<char>(road_class - 'a' + 'A')
                         : road_class;
  if (upper < 'A' || upper > 'H') {
    throw PreconditionError("iso8608_class_level", std::string(1, road_class), "one of A..H");
  }
  // Class A's geometric mean is 16e-6 m^3 and each class is 4 times the previous (ISO 8608 Table).
  return 16e-6 * std::pow(4.0, upper - 'A');
}

std::size_t iso8608_period_samples(const Iso8608Spec& spec) {
  validate(spec);
  const std::size_t n_cover = samples_covering(spec.x_end - spec.x_begin, spec.dx);
  // 1/n_min: one period must hold the longest wavelength, else it is not on the grid k / L_p.
  const double n_for_band = std::ceil(1.0 / (spec.n_min * spec.dx) - 1e-9);
  const double needed = std::max(static_cast<double>(n_cover), n_for_band);
  const std::size_t n = power_of_two_at_least(needed);
  if (n == 0) {
    const bool band_limits = n_for_band >= static_cast<double>(n_cover);
    throw SpecError(band_limits ? "road.n_min" : "road.dx",
                    format_number(band_limits ? spec.n_min : spec.dx),
                    "the profile would need more than " + std::to_string(max_period_samples) +
                        " samples at dx = " + format_number(spec.dx) + " m");
  }
  return n;
}

double iso8608_variance(const Iso8608Spec& spec) {
  const std::size_t n_period = iso8608_period_samples(spec);
  const Band band = band_of(spec, n_period);
  const double dn = 1.0 / (static_cast<double>(n_period) * spec.dx);
  double variance = 0.0;
  for (std::size_t k = band.k_min; k <= band.k_max; ++k) {
    variance += psd(spec, static_cast<double>(k) * dn) * dn;
  }
  return variance;
}

namespace detail {

/// What a period length needs, set up once: the band, the FFT plan and the buffers.
struct Iso8608Workspace {
  Iso8608Spec spec;
  std::size_t n_period = 0;  ///< N
  std::size_t n_cover = 0;   ///< samples returned
  Band band{0, 0};
  double period = 0.0;                     ///< L_p [m]
  std::vector<double> amplitude;           ///< a_k [m], k = k_min .. k_max
  std::vector<double> offset_turns;        ///< n_k x_begin reduced to [0, 1) [turns]
  std::vector<std::complex<double>> half;  ///< X_0 .. X_{N/2}
  std::vector<double> samples;             ///< one period, N
  Eigen::FFT<double> fft;
};

}  // namespace detail

Iso8608Generator::Iso8608Generator(const Iso8608Spec& spec)
    : workspace_(std::make_unique<detail::Iso8608Workspace>()) {
  detail::Iso8608Workspace& w = *workspace_;
  w.spec = spec;
  w.n_period = iso8608_period_samples(spec);
  w.n_cover = samples_covering(spec.x_end - spec.x_begin, spec.dx);
  w.band = band_of(spec, w.n_period);
  w.period = static_cast<double>(w.n_period) * spec.dx;
  const double dn = 1.0 / w.period;                 // [cycles/m]
  const double x_offset = spec.x_begin / w.period;  // [periods]
  const std::size_t n_k = w.band.k_max - w.band.k_min + 1;
  w.amplitude.resize(n_k);
  w.offset_turns.resize(n_k);
  for (std::size_t j = 0; j < n_k; ++j) {
    const auto k = static_cast<double>(w.band.k_min + j);
    w.amplitude[j] = std::sqrt(2.0 * psd(spec, k * dn) * dn);
    // 2π n_k x_begin, reduced to one turn first so that a large x_begin loses no phase accuracy.
    const double turns = k * x_offset;
    w.offset_turns[j] = turns - std::floor(turns);
  }
  w.half.assign(w.n_period / 2 + 1, std::complex<double>(0.0, 0.0));
  w.samples.assign(w.n_period, 0.0);
  w.fft.SetFlag(Eigen::FFT<double>::Unscaled);
  // One transform now builds the FFT plan and its scratch, so generate() allocates only its result.
  w.fft.inv(w.samples.data(), w.half.data(), static_cast<Eigen::Index>(w.n_period));
}

Iso8608Generator::~Iso8608Generator() = default;
Iso8608Generator::Iso8608Generator(Iso8608Generator&&) noexcept = default;
Iso8608Generator& Iso8608Generator::operator=(Iso8608Generator&&) noexcept = default;

const Iso8608Spec& Iso8608Generator::spec() const { return workspace_->spec; }
std::size_t Iso8608Generator::period_samples() const { return workspace_->n_period; }

SampledProfile Iso8608Generator::generate(unsigned long seed) {
  detail::Iso8608Workspace& w = *workspace_;
  // Half spectrum X_0 .. X_{N/2} of the unscaled inverse DFT r_i = Σ_k X_k e^{2πi k i / N}:
  // X_k = (a_k / 2) e^{iθ_k} and its conjugate at N - k together give a_k cos(2π k i / N + θ_k).
  // At the Nyquist bin (k = N/2) the cosine is real on the grid, a cos(π i + θ) = a cos θ (-1)^i.
  // Bins outside the band stay zero from the constructor.
  std::mt19937_64 engine(seed);
  for (std::size_t j = 0; j < w.amplitude.size(); ++j) {
    const std::size_t k = w.band.k_min + j;
    // 53 random bits onto [0, 1): fully specified, unlike std::uniform_real_distribution.
    const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    const double theta = 2.0 * pi * (u + w.offset_turns[j]);
    w.half[k] = (2 * k == w.n_period) ? std::complex<double>(w.amplitude[j] * std::cos(theta), 0.0)
                                      : std::polar(0.5 * w.amplitude[j], theta);
  }
  w.fft.inv(w.samples.data(), w.half.data(), static_cast<Eigen::Index>(w.n_period));
  return SampledProfile(
      w.spec.x_begin, w.spec.dx,
      std::vector<double>(w.samples.begin(),
                          w.samples.begin() + static_cast<std::ptrdiff_t>(w.n_cover)));
}

SampledProfile make_iso8608_profile(const Iso8608Spec& spec) {
  return Iso8608Generator(spec).generate(spec.seed);
}

SampledProfile moving_average(const SampledProfile& profile, double footprint) {
  if (!std::isfinite(footprint) || footprint < 0.0) {
    throw SpecError("road.footprint", format_number(footprint),
                    "the tyre footprint must be >= 0 [m]");
  }
  if (footprint == 0.0) return profile;

  const std::vector<double>& r = profile.elevations();
  const std::size_t n = r.size();
  const double dx = profile.dx();
  const double last = static_cast<double>(n - 1);

  // cumulative[i] = ∫_{x_0}^{x_i} r ds / dx, exact for the linear interpolant (trapezoids).
  std::vector<double> cumulative(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    cumulative[i] = cumulative[i - 1] + 0.5 * (r[i - 1] + r[i]);
  }
  // ∫_{x_0}^{x_0 + s dx} r ds / dx for s in [0, n-1] (index units).
  const auto integral_to = [&](double s) {
    const double cell = std::floor(s);
    const std::size_t i = cell >= last ? n - 2 : static_cast<std::size_t>(cell);
    const double t = s - static_cast<double>(i);
    return cumulative[i] + t * r[i] + 0.5 * t * t * (r[i + 1] - r[i]);
  };

  const double half_width = 0.5 * footprint / dx;  // [samples]
  std::vector<double> smoothed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double centre = static_cast<double>(i);
    const double a = std::max(0.0, centre - half_width);
    const double b = std::min(last, centre + half_width);
    smoothed[i] = (integral_to(b) - integral_to(a)) / (b - a);
  }
  return SampledProfile(profile.x_begin(), dx, std::move(smoothed));
}

}  // namespace vbi
