#pragma once
/// \file
/// run.json: every resolved key, the program version, bridge frequencies, Rayleigh coefficients,
/// step count, wall time and the integrator's counters (docs/interface.md).

#include <string>

#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/load_effects.hpp"
#include "vbi/io/config.hpp"

namespace vbi {

/// Band powers (`output.psd` signals): name -> ∫ PSD over [f1 − hw, f1 + hw] [unit²].
struct BandPowerReport {
  double f_low_hz = 0.0, f_high_hz = 0.0;
  std::vector<std::pair<std::string, double>> values;
};

/// The damage of `spec` as a JSON array, one entry per range, profile or support change, each
/// with what it reaches: [{"kind": "stiffness", "x_m": [x0, x1], "stiffness_factor": f,
/// "elements": [...], "element_factors": [...]}, {"kind": "mass", ...}, {"kind":
/// "stiffness_profile", "file": ...}, {"kind": "support", "support": n, "direction": ...,
/// "stiffness_before": k, "stiffness_after": k'}, ...] (docs/interface.md, run.json).
std::string damage_json(const BeamSpec& spec);

/// `extremes`: the dynamic amplification factors listed under "dynamic_amplification" (columns
/// that have a static counterpart). `scenario`, when given with a speed profile, adds "motion":
/// {"speed_profile": file, "speed_at_start_m_s", "speed_at_entry_m_s" (front axle at x = 0),
/// "speed_at_exit_m_s" (front axle at the deck's end), "entry_time_s", "exit_time_s"}.
std::string run_manifest_json(const Config& config, const Bridge& bridge,
                              const CrossingResult& result, double wall_time_s,
                              const BandPowerReport& band_powers = {},
                              const std::vector<ColumnExtremes>& extremes = {},
                              const Scenario* scenario = nullptr);

}  // namespace vbi
