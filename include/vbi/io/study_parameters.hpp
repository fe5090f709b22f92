#pragma once
/// \file
/// A study read from the keys (docs/interface.md, "Studies"): the `study.*` keys, the open
/// sections `[study.axis]`, `[study.draw]`, `[study.scatter]`, `[study.noise]`,
/// `[study.noise_density]` (each entry names a key or a signal), and the `ensemble.*` shorthands.
/// Every cell's scenario is made here from the keys, so an axis can be any declared key.

#include <limits>
#include <string>
#include <vector>

#include "vbi/analysis/study.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi {

struct StudyInput {
  RunSpec parameters;  ///< the keys as given (the base of every cell)
  StudyPlan plan;
  std::vector<Scenario> cells;                 ///< one per plan cell
  std::vector<RunSpec> cell_parameters;  ///< the keys of each cell (labels of the outputs)
  Study::DrawnScenario drawn;                  ///< set when the plan has draws
  Study::NominalValue nominal;
};

/// Reads the study of `config`. Throws InputError naming the key for anything the plan cannot
/// be: an axis over an unknown key or a value the key refuses, a condition with one level, a
/// distribution with invalid parameters, a draw over a key that is not a number, ... and, before
/// any cell is built, for a plan whose cells and bridges are estimated (planning_bytes) above
/// `max_memory_bytes` [B], with the estimate.
StudyInput read_study(const Config& config,
                      double max_memory_bytes = std::numeric_limits<double>::infinity());

/// What planning a study holds in memory until it ends [B]: per cell its keys, scenario and
/// signal catalogue (8 KiB, measured on the seed study: 1.5 GiB for 10^5 cells of as many
/// bridges), and one bridge per distinct structure (estimate_run's bytes of the bridge).
/// `structures` is the number of distinct bridges (at most the cells).
double planning_bytes(double cells, double structures, double bridge_bytes);

/// The Study of `input` (its cells, draws and PSD settings). A SpecError of the plan becomes the
/// InputError naming the key the user wrote (ensemble.signals when the signals came from the
/// ensemble.* shorthand).
Study make_study(const StudyInput& input);

/// Splits `a | b | c` into its trimmed values; an empty value is an InputError naming `key`.
std::vector<std::string> split_levels(const std::string& key, const std::string& text);

/// Parses `normal(m, s)`, `truncated_normal(m, s, lo, hi)`, `uniform(lo, hi)`,
/// `lognormal(mu, sigma)`; InputError naming `key` for anything else or invalid parameters.
Distribution parse_distribution(const std::string& key, const std::string& text);

}  // namespace vbi
