#pragma once
/// \file
/// ISO 8608 random road profiles (docs/theory.md §5) and tyre-patch smoothing; both produce a
/// SampledProfile. (Measured profiles: road/measured_profile.hpp.)

#include <cstddef>
#include <memory>
#include <string>

#include "vbi/road/road_profile.hpp"

namespace vbi {

/// The ISO 8608:1995 geometric-mean displacement PSD level G_d(n0), n0 = 0.1 cycles/m, of a road
/// class [m^3]: A = 16e-6, B = 64e-6, ... H = 262144e-6 (a factor 4 a class). This is the ISO
/// geometric mean, not VBI-2D's arithmetic class centre (20e-6 for A; docs/theory.md §5.1).
/// Accepts 'A'..'H' (and lower case); PreconditionError otherwise (the key is checked by io/).
double iso8608_class_level(char road_class);

/// What to generate. G_d(n) = psd_level (n / n0)^(-waviness), n0 = 0.1 cycles/m, one-sided.
struct Iso8608Spec {
  double psd_level = 16e-6;  ///< G_d(n0) [m^3]; default: class A geometric mean
  double waviness = 2.0;     ///< w [-]
  double n_min = 0.01;       ///< lowest spatial frequency [cycles/m]
  double n_max = 4.0;        ///< highest spatial frequency [cycles/m], at most 1/(2 dx)
  unsigned long seed = 1;    ///< seed of the random phases (std::mt19937_64)
  double x_begin = 0.0;      ///< start of the range to cover [m]
  double x_end = 0.0;        ///< end of the range to cover [m]; must be set, > x_begin
  double dx = 0.01;          ///< sample spacing [m]
};

/// Number of samples N of one period L_p = N dx of the generated profile: the smallest power of
/// two (at least 4) that is >= the number of samples covering [x_begin, x_end] and has
/// N dx >= 1/n_min, so that the profile does not repeat within the covered range and the lowest
/// frequency band is on the grid k / L_p. Validates the spec (as make_iso8608_profile).
std::size_t iso8608_period_samples(const Iso8608Spec& spec);

/// Variance of the generated process, σ_r² = Σ_k G_d(n_k) Δn over the frequencies actually used
/// (n_k = k/L_p in [n_min, n_max], Δn = 1/L_p) [m^2]. It differs from the continuous integral
/// G_d(n0) n0² (1/n_min - 1/n_max) (w = 2) by the discretisation of the spectrum, which is coarse
/// near n_min for short profiles. Validates the spec.
double iso8608_variance(const Iso8608Spec& spec);

/// One realisation of an ISO 8608 profile, by the spectral representation (docs/theory.md §5.2;
/// Shinozuka & Jan 1972, JSV 25:111–128)
///   r(x) = Σ_k sqrt(2 G_d(n_k) Δn) cos(2π n_k x + φ_k),  n_k = k / L_p,  Δn = 1 / L_p,
/// over the integers k with n_min <= n_k <= n_max. With Δn = 1/L_p the cosines are orthogonal over
/// a period, so the mean square over one period is exactly iso8608_variance() (but for a term at
/// n_max = 1/(2 dx), the Nyquist frequency, whose samples a cos θ (-1)^i have mean square
/// a² cos²θ, a²/2 only on average). The sum is
/// evaluated at x_i = x_begin + i dx by one real inverse FFT of length N (Eigen FFT module),
/// O(N log N). This one-off call also builds the FFT tables and allocates its buffers, which cost
/// more than the transform itself, so Monte-Carlo loops should use Iso8608Generator, which keeps
/// them.
///
/// Phases: φ_k = 2π (e() >> 11) 2^-53 with e = std::mt19937_64(seed), one draw per k in increasing
/// k. Both the engine and this mapping are fully specified by the standard (unlike
/// std::uniform_real_distribution), so a seed gives the same phases on every machine, standard
/// library and thread count; the elevations are then identical for the same build.
///
/// The result covers [x_begin, x_end] (its last sample lies at or up to one dx beyond x_end).
/// Throws InputError naming the key: road.psd_level (> 0), road.waviness (> 0), road.n_min /
/// road.n_max (0 < n_min < n_max <= 1/(2 dx), and at least one k in the band), road.dx (> 0),
/// road.x_begin, road.x_end (> x_begin), all finite; road.n_min or road.x_end also when the period
/// would exceed 2^26 samples.
SampledProfile make_iso8608_profile(const Iso8608Spec& spec);

namespace detail {
struct Iso8608Workspace;
}

/// make_iso8608_profile for many seeds of one spec, as a Monte-Carlo thread needs: validates once
/// and keeps the FFT plan, the amplitudes and the buffers, so that generate() allocates only the
/// profile it returns (re-allocating the FFT's tables every sample costs more than the transform).
/// One per thread (not thread-safe); generate(s) equals make_iso8608_profile with spec.seed = s.
class Iso8608Generator {
 public:
  /// Validates as make_iso8608_profile; spec.seed is not used.
  explicit Iso8608Generator(const Iso8608Spec& spec);
  ~Iso8608Generator();
  Iso8608Generator(Iso8608Generator&&) noexcept;
  Iso8608Generator& operator=(Iso8608Generator&&) noexcept;
  Iso8608Generator(const Iso8608Generator&) = delete;
  Iso8608Generator& operator=(const Iso8608Generator&) = delete;

  SampledProfile generate(unsigned long seed);
  const Iso8608Spec& spec() const;
  std::size_t period_samples() const;  ///< N, as iso8608_period_samples()

 private:
  std::unique_ptr<detail::Iso8608Workspace> workspace_;
};

/// Tyre-patch moving average (docs/theory.md §5.2; Harris et al. 2007): the centred mean of the
/// linearly interpolated profile over a window of length `footprint` [m],
///   r̄(x_i) = (1/footprint) ∫_{x_i - footprint/2}^{x_i + footprint/2} r(s) ds,
/// integrated exactly for the piecewise-linear r, so a sine of wavelength λ is scaled by
/// sin(π L/λ)/(π L/λ), L = footprint, up to the interpolation error. Within footprint/2 of an end
/// the window is cut to the covered range (and the mean taken over what is left): the result keeps
/// the input's grid and range; make the input longer by footprint/2 at each end where that matters.
/// footprint = 0 returns the input; footprint < 0 or not finite throws
/// SpecError(road_footprint).
SampledProfile moving_average(const SampledProfile& profile, double footprint);

}  // namespace vbi
