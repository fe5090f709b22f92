#pragma once
/// \file
/// The columns a crossing of a scenario records, known before anything is integrated: what a
/// study's input checks (a noise entry must name a recorded column or its kind) ask of the
/// coupled system without building one.

#include <vector>

#include "vbi/analysis/scenario.hpp"
#include "vbi/recording/probe.hpp"

namespace vbi {

/// The probes of a crossing of `scenario` in history.csv order (t first): the bridge's, each
/// vehicle's, then the sensor layout's (recording/crossing_probes.hpp on the scenario's beam).
/// Throws PreconditionError if the scenario has no vehicle (a moving force).
std::vector<Probe> recorded_columns(const Scenario& scenario);

}  // namespace vbi
