#pragma once
/// \file
/// The frequency of the highest peak of a spectrum in a search band, between the bins.
///
/// Grid and resolution are different things. A record of duration T zero-padded to n_fft
/// samples gives bins fs / n_fft apart: that is only the grid on which the spectrum is drawn
/// (padding interpolates the same spectrum more finely). What the record can tell apart is set
/// by T: two peaks closer than about the Rayleigh resolution 1/T (rectangular window; about
/// 2/T with a Hann window, whose main lobe is ±2/T wide) merge into one, and in a noisy record a
/// single peak's position is uncertain to a fraction of 1/T that grows with the noise. No
/// amount of zero padding improves either. The interpolation below only removes the grid's
/// quantisation, to well under a bin, for an isolated peak.

#include <optional>

#include "vbi/signal/spectrum.hpp"

namespace vbi {

/// The highest peak of a spectrum in a band.
struct SpectralPeak {
  double frequency_hz = 0.0;  ///< [Hz]
  double peak_density = 0.0;  ///< the density at the peak [unit²/Hz]
  /// The largest bin of the band is its first or last bin: the maximum may lie outside the band
  /// (or the band cuts a peak's flank); frequency_hz and peak_density are that bin's.
  bool at_edge = false;
};

/// The highest peak of `spectrum` (uniform bins, as periodogram() and welch() give) among its bins
/// with f_low_hz <= f_k <= f_high_hz: the largest such bin k (the lowest one if several are
/// equal); unless it is the band's first or last bin (at_edge), the vertex of the parabola
/// through (f_{k-1}, ln P_{k-1}), (f_k, ln P_k), (f_{k+1}, ln P_{k+1}) (Gaussian interpolation):
///   δ = (ln P_{k-1} - ln P_{k+1}) / (2 (ln P_{k-1} - 2 ln P_k + ln P_{k+1})),   |δ| <= 1/2,
///   frequency = f_k + δ Δf,   peak_density = exp(ln P_k - (ln P_{k-1} - ln P_{k+1}) δ / 4).
/// It is exact for a Gaussian peak. For the Hann-windowed periodogram of a noise-free sine its
/// bias, measured over a bin (tests/signal/peak_frequency_test.cpp), is at most 0.016 bins
/// without zero padding, 7.8·10⁻⁴ bins of fs / n_fft at n_fft = 4 N and 5·10⁻⁵ at 16 N: far
/// below what noise and a nearby peak do to the estimate (file comment).
/// If a neighbour's density is not > 0 (no logarithm), the bin itself is returned.
/// Throws PreconditionError if the spectrum has fewer than 2 bins, frequency and density differ in
/// size, f_low_hz >= f_high_hz (or either is not finite), the band reaches outside
/// [f_0, f_last], or no bin lies in it.
SpectralPeak find_peak(const Spectrum& spectrum, double f_low_hz, double f_high_hz);

/// The highest local maximum of `spectrum` strictly inside the band: the largest bin k of the band
/// with P_{k-1} < P_k >= P_{k+1} and both neighbours in the band, refined as find_peak refines
/// it. Unlike find_peak's largest bin, it is never the edge of a band whose flank a stronger
/// peak outside lifts (a vehicle spectrum's axle hop above a bridge frequency): that is no
/// identification, and then the band holds no local maximum: nullopt. Throws as find_peak.
std::optional<SpectralPeak> find_interior_peak(const Spectrum& spectrum, double f_low_hz,
                                               double f_high_hz);

/// The Rayleigh resolution 1 / T of a record of duration T [s] [Hz]: roughly the closest two
/// peaks can be and still be separated (see the file comment). Throws PreconditionError for
/// T <= 0 or not finite.
double rayleigh_resolution_hz(double record_duration_s);

}  // namespace vbi
