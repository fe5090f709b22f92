#pragma once
/// \file
/// run.json: every resolved key, the program version, bridge frequencies, Rayleigh coefficients,
/// step count, wall time and the integrator's counters (INTERFACE.md).

#include <string>

#include "vbi/analysis/crossing.hpp"
#include "vbi/io/config.hpp"

namespace vbi {

std::string run_manifest_json(const Config& config, const Bridge& bridge, const CrossingResult& result,
                              double wall_time_s);

}  // namespace vbi
