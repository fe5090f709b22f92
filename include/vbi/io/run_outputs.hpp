#pragma once
/// \file
/// `vbi run` in memory: one crossing of the keys of a Config, with the spectra of `output.psd`
/// and the run.json text, everything the command writes (history.csv, psd.csv, run.json) but
/// nothing written. The command line (src/app/run_command.cpp) and the Python module
/// (python/vbi_module.cpp) both run through it, so they give the same numbers and the same errors.

#include <functional>
#include <string>

#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/load_effects.hpp"
#include "vbi/io/config.hpp"

namespace vbi {

struct RunOutputs {
  CrossingResult result;     ///< result.history: history.csv
  HistoryTable psd{{}, 0};   ///< psd.csv: frequency_hz, one column per output.psd signal
  bool has_psd = false;      ///< output.psd named signals (else psd.csv is not written)
  std::string manifest;      ///< run.json
  std::vector<ColumnExtremes> extremes;  ///< extremes.csv: every column's max and min, DAF
  double wall_time_s = 0.0;  ///< from the bridge's assembly to the end of the crossing
};

/// Reads the keys of `config`, runs the crossing and computes the spectra of output.psd (the
/// signals are checked before anything is returned: a bad name is an error, not a missing column).
/// `before_build` is called with the scenario before the bridge is built (the command line's
/// --max-memory / --max-time check). Throws InputError, SpecError (the caller names the key with
/// with_key) and NumericalError like `vbi run`.
RunOutputs run_outputs(const Config& config,
                       const std::function<void(const Scenario&)>& before_build = {});

}  // namespace vbi
