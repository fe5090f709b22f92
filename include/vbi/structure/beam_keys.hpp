#pragma once
/// \file
/// The keys of the beam and its damping (bridge.spans, bridge.elements_per_span, E, J, mu, the
/// damping ratio and modes, the supports, damage, profiles and support damage; docs/interface.md),
/// declared beside the specs they set. bridge.table and bridge.preset, which set several of them
/// from a table, are io's (io/bridge_table.hpp).

#include "vbi/core/parameter_list.hpp"
#include "vbi/structure/beam_spec.hpp"
#include "vbi/structure/rayleigh_damping.hpp"

namespace vbi {

/// Binds the beam's keys to the fields of `beam` and `damping` (their values are the defaults).
void declare_beam_keys(ParameterList& list, BeamSpec& beam, RayleighSpec& damping);

}  // namespace vbi
