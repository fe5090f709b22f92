#pragma once
/// \file
/// The damage indicators a study computes from each signal, as a registry: one entry an
/// indicator, with its name (study.indicators), its unit and how it is computed from the signal
/// and its spectrum. A new indicator is one enumerator and one entry (src/analysis/indicator.cpp).

#include <string>
#include <vector>

#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/signal/spectrum.hpp"

namespace vbi {

/// The indicators of a signal.
enum class Indicator { band_power, rms, peak_frequency };
inline constexpr Indicator all_indicators[] = {Indicator::band_power, Indicator::rms,
                                               Indicator::peak_frequency};

/// What an indicator is computed from: one signal's samples in its window, their periodogram and
/// the study group's bands.
struct IndicatorInput {
  const std::vector<double>& signal;  ///< [signal unit]
  const Spectrum& spectrum;           ///< its one-sided PSD [unit²/Hz]
  FrequencyBand power_band;           ///< band_power's band [Hz]
  FrequencyBand peak_band;            ///< peak_frequency's search band [Hz]
};

struct IndicatorDefinition {
  Indicator indicator;
  const char* name;  ///< as study.indicators spells it
  /// Its unit from the signal's unit ("m/s^2" -> "(m/s^2)^2" for band_power).
  std::string (*unit)(const std::string& signal_unit);
  /// Its value; NaN when it identifies nothing (only where `may_be_unidentified`).
  double (*value)(const IndicatorInput& input);
  /// A NaN value is an answer ("no peak in the search band"), not a failed sample.
  bool may_be_unidentified;
};

/// The entry of `indicator`.
const IndicatorDefinition& indicator_definition(Indicator indicator);
/// Its name (study.indicators).
const char* to_string(Indicator indicator);
/// "(unit)^2" for band_power, "unit" for rms, "Hz" for peak_frequency.
std::string indicator_unit(Indicator indicator, const std::string& signal_unit);

}  // namespace vbi
