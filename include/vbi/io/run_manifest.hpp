#pragma once
/// \file
/// run.json: every resolved key, the program version, bridge frequencies, Rayleigh coefficients,
/// step count, wall time and the integrator's counters (docs/interface.md).

#include <string>

#include "vbi/analysis/crossing.hpp"
#include "vbi/io/config.hpp"

namespace vbi {

/// Band powers (`output.psd` signals): name -> ∫ PSD over [f1 − hw, f1 + hw] [unit²].
struct BandPowerReport {
  double f_low_hz = 0.0, f_high_hz = 0.0;
  std::vector<std::pair<std::string, double>> values;
};

/// The damage ranges of `spec`, each with the elements (0-based) whose EJ it multiplies, as a
/// JSON array: [{"x_m": [x0, x1], "stiffness_factor": f, "elements": [...]}, ...].
std::string damage_json(const BeamSpec& spec);

std::string run_manifest_json(const Config& config, const Bridge& bridge,
                              const CrossingResult& result, double wall_time_s,
                              const BandPowerReport& band_powers = {});

}  // namespace vbi
