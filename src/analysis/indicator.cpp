#include "vbi/analysis/indicator.hpp"

#include <cmath>
#include <iterator>

#include "vbi/signal/peak_frequency.hpp"

namespace vbi {
namespace {

double band_power(const IndicatorInput& in) {
  return SpectralAnalyzer::band_power(in.spectrum, in.power_band);
}

double rms(const IndicatorInput& in) {
  double sum_of_squares = 0;
  for (double v : in.signal) sum_of_squares += v * v;
  return std::sqrt(sum_of_squares / static_cast<double>(in.signal.size()));
}

/// The interior peak of the spectrum in the search band; NaN when it has none there.
double peak_frequency(const IndicatorInput& in) {
  const auto peak = find_interior_peak(in.spectrum, in.peak_band.low_hz, in.peak_band.high_hz);
  return peak ? peak->frequency_hz : std::nan("");
}

/// In the order of the enumerators.
const IndicatorDefinition registry[] = {
    {Indicator::band_power, "band_power",
     [](const std::string& unit) { return "(" + unit + ")^2"; }, band_power, false},
    {Indicator::rms, "rms", [](const std::string& unit) { return unit; }, rms, false},
    {Indicator::peak_frequency, "peak_frequency",
     [](const std::string&) { return std::string("Hz"); }, peak_frequency, true},
};
static_assert(std::size(registry) == std::size(all_indicators), "one entry an indicator");

}  // namespace

const IndicatorDefinition& indicator_definition(Indicator indicator) {
  return registry[static_cast<std::size_t>(indicator)];
}

const char* to_string(Indicator indicator) { return indicator_definition(indicator).name; }

std::string indicator_unit(Indicator indicator, const std::string& signal_unit) {
  return indicator_definition(indicator).unit(signal_unit);
}

}  // namespace vbi
