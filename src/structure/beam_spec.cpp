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
  // Single values (spans > 0, E, J, mu > 0, factors > 0, x0 <= x1) are checked where the keys
  // are read; the invariant between them is that damage lies on the bridge.
  if (spec.span_lengths.empty())
    throw SpecError(ParameterId::bridge_spans, "", "give at least one span length [m]");
  const double length = spec.total_length();
  for (const DamageRange& d : spec.damage) {
    const std::string text = format_number(d.x_begin) + ":" + format_number(d.x_end) + ":" +
                             format_number(d.stiffness_factor);
    if (!(d.x_begin <= d.x_end))
      throw SpecError(ParameterId::bridge_damage, text, "a range x0:x1:factor needs x0 <= x1 [m]");
    if (d.x_begin < 0.0 || d.x_end > length)
      throw SpecError(
          ParameterId::bridge_damage, text,
          "the range must lie on the bridge, within [0, " + format_number(length) + "] m");
    if (spec.elements_per_span >= 1 && damaged_elements(spec, d).empty())
      throw SpecError(ParameterId::bridge_damage, text,
                      "the range holds no element centre, so it would damage nothing (elements "
                      "are " +
                          format_number(spec.span_lengths.front() / spec.elements_per_span) +
                          " m long on the first span; widen the range or refine the mesh)");
  }
}

std::vector<int> damaged_elements(const BeamSpec& spec, const DamageRange& range) {
  std::vector<int> elements;
  double x0 = 0.0;
  int index = 0;
  for (double span : spec.span_lengths) {
    const double h = span / spec.elements_per_span;
    for (int k = 0; k < spec.elements_per_span; ++k, ++index) {
      const double centre = x0 + (k + 0.5) * h;
      if (centre >= range.x_begin && centre <= range.x_end) elements.push_back(index);
    }
    x0 += span;
  }
  return elements;
}

}  // namespace vbi
