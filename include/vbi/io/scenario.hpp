#pragma once
/// \file
/// Config (text) -> typed, validated specifications in SI units. Each reader throws InputError
/// naming the key for anything unparsable or out of range.

#include "vbi/io/config.hpp"
#include "vbi/structure/beam_spec.hpp"
#include "vbi/structure/rayleigh_damping.hpp"

namespace vbi {

BeamSpec read_beam_spec(const Config& config);        ///< `bridge.*` geometry, material, damage
RayleighSpec read_rayleigh_spec(const Config& config);  ///< `bridge.damping_*`

}  // namespace vbi
