#include "vbi/io/scenario.hpp"

#include <sstream>

#include "vbi/core/error.hpp"

namespace vbi {

BeamSpec read_beam_spec(const Config& config) {
  BeamSpec spec;
  spec.span_lengths = config.number_list("bridge.spans");
  spec.elements_per_span = static_cast<int>(config.integer("bridge.elements_per_span"));
  spec.youngs_modulus = config.number("bridge.youngs_modulus");
  spec.second_moment_of_area = config.number("bridge.second_moment_of_area");
  spec.mass_per_length = config.number("bridge.mass_per_length");
  for (const std::string& item : config.text_list("bridge.damage")) {
    std::stringstream stream(item);
    std::string part;
    std::vector<double> parts;
    while (std::getline(stream, part, ':')) {
      try {
        parts.push_back(parse_number("bridge.damage", part));
      } catch (const InputError&) {
        parts.clear();
        break;
      }
    }
    if (parts.size() != 3)
      throw InputError("bridge.damage", item, "each range must be x0:x1:factor (numbers, x in m)");
    spec.damage.push_back({parts[0], parts[1], parts[2]});
  }
  validate(spec);
  return spec;
}

RayleighSpec read_rayleigh_spec(const Config& config) {
  RayleighSpec spec;
  spec.damping_ratio = config.number("bridge.damping_ratio");
  std::vector<double> modes;
  try {
    modes = config.number_list("bridge.damping_modes");
  } catch (const InputError&) {
    throw InputError("bridge.damping_modes", config.text("bridge.damping_modes"),
                     "must be two mode numbers i,j (integers >= 1)");
  }
  if (modes.size() != 2 || modes[0] != static_cast<int>(modes[0]) ||
      modes[1] != static_cast<int>(modes[1]))
    throw InputError("bridge.damping_modes", config.text("bridge.damping_modes"),
                     "must be two mode numbers i,j (integers >= 1)");
  spec.mode_i = static_cast<int>(modes[0]);
  spec.mode_j = static_cast<int>(modes[1]);
  validate(spec);
  return spec;
}

}  // namespace vbi
