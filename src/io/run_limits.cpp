#include "vbi/io/run_limits.hpp"

#include <algorithm>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi {
namespace {

std::string gib(double bytes) { return format_number(std::round(bytes / (1u << 30) * 100) / 100); }

}  // namespace

void check_run_fits(const RunLimits& limits, const Scenario& scenario, double bridge_copies,
                    double history_copies) {
  // A SpecError of the estimate (a step too large) reaches the caller as it is, to be named as
  // the configuration gave its key (with_key_locations).
  const RunEstimate e = estimate_run(scenario);
  const double bridge = e.bridge_bytes * bridge_copies, history = e.history_bytes * history_copies;
  if (bridge + history <= limits.max_memory_bytes && e.seconds <= limits.max_seconds) return;
  const std::string what =
      "the run would need about " + gib(bridge + history) + " GiB (" +
      format_number(e.n_bridge_dofs) + " bridge DOFs: " + gib(bridge) + " GiB; " +
      format_number(e.n_steps) + " steps x " + format_number(e.n_columns) +
      " history columns: " + gib(history) + " GiB) and about " +
      format_number(std::round(e.seconds)) + " s; the limits are " + gib(limits.max_memory_bytes) +
      " GiB (--max-memory) and " + format_number(limits.max_seconds) + " s (--max-time)";
  // Blame what dominates: the mesh or the number of steps.
  if (bridge >= history)
    throw with_key(SpecError("bridge.elements_per_span",
                             std::to_string(scenario.beam.elements_per_span), what));
  throw with_key(SpecError("solver.dt", format_number(scenario.solver.dt), what));
}

void check_study_fits(const RunLimits& limits, const StudyInput& input, int threads) {
  Scenario slowest = input.cells.front();
  for (const Scenario& c : input.cells)
    if (c.motion.speed < slowest.motion.speed) slowest = c;
  const std::vector<std::size_t> structure = structure_indices(input.cells);
  const std::size_t structures = *std::max_element(structure.begin(), structure.end()) + 1;
  check_run_fits(limits, slowest, static_cast<double>(structures),
                 static_cast<double>(threads > 0 ? threads : 2));
}

void check_study_results_fit(const RunLimits& limits, const Study& study, const StudyInput& input) {
  // The spectra are streamed (io/hdf5_store); what the summary holds per sample is its scalars
  // (analysis/study_table): indicators, draws, driven speed, status, and where its spectra are.
  const StudyPlan& plan = study.plan();
  const double per_sample = 8.0 * (static_cast<double>(plan.signals.size()) *
                                       static_cast<double>(plan.indicators.size()) +
                                   static_cast<double>(plan.draws.size()) + 1.0) +
                            8.0 + 4.0 + 1.0;  // spectra row, spectra file, status
  const double bytes = per_sample * static_cast<double>(plan.n_samples());
  if (bytes > limits.max_memory_bytes)
    throw InputError(
        input.parameters.study.replicates ? "study.replicates" : "ensemble.profiles",
        std::to_string(plan.replicates),
        "the per-sample values of " + std::to_string(plan.n_samples()) +
            " samples would need about " + gib(bytes) + " GiB (" +
            format_number(std::round(per_sample)) +
            " B a sample); lower the signals, indicators or samples, or raise --max-memory");
}

namespace {

StudyInput read_fitting_study(const Config& config, const RunLimits& limits, int threads) {
  StudyInput input = with_key_locations(config, [&] { return read_study(config, limits.max_memory_bytes); });
  check_study_fits(limits, input, threads);
  return input;
}

}  // namespace

CheckedStudy::CheckedStudy(const Config& config, const RunLimits& limits, int threads)
    : input(read_fitting_study(config, limits, threads)),
      study(with_key_locations(config, [&] { return make_study(input); })) {
  check_study_results_fit(limits, study, input);
}

}  // namespace vbi
