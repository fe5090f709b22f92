#include "vbi/structure/beam_spec.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

double BeamSpec::total_length() const {
  return std::accumulate(span_lengths.begin(), span_lengths.end(), 0.0);
}

void validate(const BeamSpec& spec) {
  if (spec.span_lengths.empty())
    throw InputError("bridge.spans", "", "give at least one span length [m]");
  for (double span : spec.span_lengths)
    if (!(span > 0.0) || !std::isfinite(span))
      throw InputError("bridge.spans", format_number(span), "every span length must be > 0 [m]");
  if (spec.elements_per_span < 1)
    throw InputError("bridge.elements_per_span", std::to_string(spec.elements_per_span),
                     "must be an integer >= 1");
  const auto positive = [](const char* key, double value, const char* unit) {
    if (!(value > 0.0) || !std::isfinite(value))
      throw InputError(key, format_number(value), std::string("must be > 0 ") + unit);
  };
  positive("bridge.youngs_modulus", spec.youngs_modulus, "[Pa]");
  positive("bridge.second_moment_of_area", spec.second_moment_of_area, "[m^4]");
  positive("bridge.mass_per_length", spec.mass_per_length, "[kg/m]");
  const double length = spec.total_length();
  for (const DamageRange& d : spec.damage) {
    const std::string text = format_number(d.x_begin) + ":" + format_number(d.x_end) + ":" +
                             format_number(d.stiffness_factor);
    if (!(d.x_begin <= d.x_end))
      throw InputError("bridge.damage", text, "a range x0:x1:factor needs x0 <= x1 [m]");
    if (d.x_begin < 0.0 || d.x_end > length)
      throw InputError(
          "bridge.damage", text,
          "the range must lie on the bridge, within [0, " + format_number(length) + "] m");
    if (!(d.stiffness_factor > 0.0) || !std::isfinite(d.stiffness_factor))
      throw InputError("bridge.damage", text, "the stiffness factor must be > 0");
  }
}

}  // namespace vbi
