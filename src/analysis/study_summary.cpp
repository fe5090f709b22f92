#include "vbi/analysis/study_summary.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"

namespace vbi {

PowerAnalysisOptions power_options(const PowerSettings& settings) {
  PowerAnalysisOptions options;
  options.crossings = settings.crossings;
  options.target_auc = settings.target_auc;
  options.false_detection = settings.false_detection;
  options.false_alarm_rate = settings.false_alarm_rate;
  options.paired = true;
  return options;
}

StudySummary summarize(const Study& study, const std::vector<SampleResult>& results,
                       int n_threads) {
  StudyTable table(study.plan());
  std::vector<const SampleResult*> by_index(study.plan().n_samples(), nullptr);
  for (const SampleResult& r : results)
    if (table.add(r)) by_index[r.index] = &r;
  return summarize(
      study, table,
      [&](std::size_t index, std::size_t signal) -> const std::vector<double>* {
        const SampleResult* r = by_index[index];
        return r && signal < r->psd.size() && !r->psd[signal].empty() ? &r->psd[signal] : nullptr;
      },
      n_threads);
}

namespace {

/// A power analysis to run: a level's values against its reference's, and where its result goes
/// (the slots of the group, the indicator and the level in the summary).
struct PowerTask {
  std::size_t group_slot, indicator_slot, level_slot;
  const std::vector<double>* reference;
  const std::vector<double>* changed;
};

/// Level `l` of indicator column `q` of group `g`: quantiles and the paired fraction, its power
/// analysis queued in `tasks` (the group and indicator slots given).
LevelSummary summarize_level(const StudyPlan& p, const StudyTable& table, std::size_t g,
                             std::size_t l, std::size_t q, const std::vector<double>& reference,
                             PowerTask slots, std::vector<PowerTask>& tasks) {
  const std::vector<double>& v = table.values(g * p.n_levels() + l, q);
  LevelSummary level;
  level.level = l;
  level.label = p.condition.labels[l];
  if (!p.condition.change.empty()) level.change = p.condition.change[l];
  for (double x : v) level.n_ok += std::isfinite(x) ? 1 : 0;
  level.median = percentile(v, 50);
  level.p05 = percentile(v, 5);
  level.p95 = percentile(v, 95);
  level.is_reference = l == 0;
  if (l > 0) {
    level.paired_fraction_increase = 1.0 - paired_fraction_decrease(reference, v);
    slots.reference = &reference;
    slots.changed = &v;
    tasks.push_back(slots);
  }
  return level;
}

/// Group `g`'s summary of every indicator of every signal its reference cell has, its power
/// analyses queued in `tasks` (the group's slot in the summary given).
GroupSummary summarize_group(const Study& study, const StudyTable& table, std::size_t g,
                             std::size_t group_slot, std::vector<PowerTask>& tasks) {
  const StudyPlan& p = study.plan();
  const std::size_t n_ind = p.indicators.size();
  GroupSummary group;
  group.group = g;
  group.label = p.group_label(g);
  group.reference_f1_hz = study.reference_f1_hz(g);
  group.band = study.band(g);
  group.search_band = study.search_band(g);
  const std::size_t reference_cell = g * p.n_levels();
  for (std::size_t j = 0; j < p.signals.size(); ++j) {
    if (!study.applies(j, reference_cell) || !table.cell_seen(reference_cell)) continue;
    for (std::size_t k = 0; k < n_ind; ++k) {
      const std::size_t q = j * n_ind + k;
      IndicatorSummary ind;
      ind.signal = j;
      ind.indicator = p.indicators[k];
      ind.name = p.signals[j] + "_" + to_string(p.indicators[k]);
      ind.unit = indicator_unit(p.indicators[k], study.signal_unit(j));
      const std::vector<double>& reference = table.values(reference_cell, q);
      for (std::size_t l = 0; l < p.n_levels(); ++l) {
        const std::size_t cell = g * p.n_levels() + l;
        if (!table.cell_seen(cell) || !study.applies(j, cell)) continue;
        const PowerTask slots{group_slot, group.indicators.size(), ind.levels.size(), nullptr,
                              nullptr};
        ind.levels.push_back(summarize_level(p, table, g, l, q, reference, slots, tasks));
      }
      group.indicators.push_back(std::move(ind));
    }
  }
  return group;
}

/// The power analyses of `tasks` (the work of a summary), in parallel, into their levels; then
/// each indicator's first level detected.
void add_power_analyses(const std::vector<PowerTask>& tasks, const PowerAnalysisOptions& options,
                        int threads, StudySummary& summary) {
  std::vector<PowerAnalysis> powers(tasks.size());
#pragma omp parallel for schedule(dynamic) num_threads(threads)
  for (long t = 0; t < static_cast<long>(tasks.size()); ++t) {
    const PowerTask& task = tasks[static_cast<std::size_t>(t)];
    powers[static_cast<std::size_t>(t)] = analyse_power(*task.reference, *task.changed, options);
  }
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const PowerTask& task = tasks[t];
    IndicatorSummary& ind = summary.groups[task.group_slot].indicators[task.indicator_slot];
    ind.levels[task.level_slot].power = std::move(powers[t]);
  }
  for (GroupSummary& g : summary.groups)
    for (IndicatorSummary& ind : g.indicators)
      for (const LevelSummary& l : ind.levels)
        if (!l.is_reference && !ind.first_detected_level && l.power.crossings_needed)
          ind.first_detected_level = l.level;
}

/// The 5, 50 and 95 % quantiles of each of `n_bins` bins over the `kept` spectra of `reservoir`
/// (bin-major, `capacity` a bin), into q.p05, q.p50, q.p95; the bins in parallel when large.
void bin_quantiles(const std::vector<double>& reservoir, std::size_t n_bins, std::size_t capacity,
                   std::size_t kept, int threads, PsdQuantiles& q) {
  static const std::vector<double> quantile_levels{5, 50, 95};
  q.p05.resize(n_bins);
  q.p50.resize(n_bins);
  q.p95.resize(n_bins);
  const bool parallel = threads > 1 && kept * n_bins > 100000;
#pragma omp parallel num_threads(threads) if (parallel)
  {
    std::vector<double> column;
    column.reserve(kept);
    double quantiles[3];
#pragma omp for schedule(static)
    for (long b = 0; b < static_cast<long>(n_bins); ++b) {
      // A non-finite PSD value is left out, as percentile() leaves it out.
      column.clear();
      const double* values = &reservoir[static_cast<std::size_t>(b) * capacity];
      for (std::size_t i = 0; i < kept; ++i)
        if (std::isfinite(values[i])) column.push_back(values[i]);
      percentiles_by_selection(column, quantile_levels, quantiles);
      q.p05[static_cast<std::size_t>(b)] = quantiles[0];
      q.p50[static_cast<std::size_t>(b)] = quantiles[1];
      q.p95[static_cast<std::size_t>(b)] = quantiles[2];
    }
  }
}

/// The PSD quantiles of signal `j` in `cell` over its ok replicates, or none without any: the
/// sum over every ok replicate (in index order, as a single pass over a list would add them), the
/// quantiles over the reservoir of the first ones (bin-major, so that a bin's values are
/// contiguous; `reservoir` is the caller's, reused).
std::optional<PsdQuantiles> cell_spectrum_quantiles(const Study& study, const StudyTable& table,
                                                    const SpectrumFetch& fetch, std::size_t cell,
                                                    std::size_t j, int threads,
                                                    std::vector<double>& reservoir) {
  const StudyPlan& p = study.plan();
  const std::size_t n_bins = study.frequency_grid().size();
  const std::size_t capacity = std::min(p.replicates, psd_quantile_reservoir);
  std::vector<double> sum(n_bins, 0.0);
  std::size_t count = 0, kept = 0;
  for (std::size_t r = 0; r < p.replicates; ++r) {
    const std::size_t index = cell * p.replicates + r;
    if (table.status(index) != SampleStatus::ok) continue;
    const std::vector<double>* psd = fetch(index, j);
    if (psd == nullptr || psd->empty()) continue;
    for (std::size_t b = 0; b < n_bins; ++b) sum[b] += (*psd)[b];
    ++count;
    if (kept < capacity) {
      for (std::size_t b = 0; b < n_bins; ++b) reservoir[b * capacity + kept] = (*psd)[b];
      ++kept;
    }
  }
  if (count == 0) return std::nullopt;
  PsdQuantiles q;
  q.group = cell / p.n_levels();
  q.level = cell % p.n_levels();
  q.signal = j;
  q.mean.resize(n_bins);
  for (std::size_t b = 0; b < n_bins; ++b) q.mean[b] = sum[b] / static_cast<double>(count);
  bin_quantiles(reservoir, n_bins, capacity, kept, threads, q);
  return q;
}

}  // namespace

StudySummary summarize(const Study& study, const StudyTable& table, const SpectrumFetch& fetch,
                       int n_threads, const ProgressCallback& progress) {
  const StudyPlan& p = study.plan();
  StudySummary summary;
  summary.n_planned = p.n_samples();
  summary.n_done = table.n_done();
  for (std::size_t i = 0; i < table.n_samples(); ++i)
    if (table.done(i)) (table.status(i) == SampleStatus::ok ? summary.n_ok : summary.n_failed)++;
  std::vector<bool> group_seen(p.n_groups(), false);
  for (std::size_t cell = 0; cell < p.n_cells(); ++cell)
    if (table.cell_seen(cell)) group_seen[cell / p.n_levels()] = true;

  // The groups' indicator summaries; the power analyses are the work, run in parallel.
  std::vector<PowerTask> tasks;
  for (std::size_t g = 0; g < p.n_groups(); ++g)
    if (group_seen[g])
      summary.groups.push_back(summarize_group(study, table, g, summary.groups.size(), tasks));
  const int threads = n_threads > 0 ? n_threads : omp_get_max_threads();
  add_power_analyses(tasks, power_options(p.power), threads, summary);

  // PSD quantiles per group, level and signal over the replicates, streamed one cell and signal
  // at a time (the spectra are fetched serially, in index order).
  const std::size_t capacity = std::min(p.replicates, psd_quantile_reservoir);
  std::vector<double> reservoir(study.frequency_grid().size() * capacity);  // [bin][replicate]
  for (std::size_t cell = 0; cell < p.n_cells(); ++cell) {
    if (progress) progress("spectra quantiles", cell, p.n_cells());
    if (!table.cell_seen(cell)) continue;
    for (std::size_t j = 0; j < p.signals.size(); ++j)
      if (auto q = cell_spectrum_quantiles(study, table, fetch, cell, j, threads, reservoir))
        summary.psd.push_back(std::move(*q));
  }
  if (progress) progress("spectra quantiles", p.n_cells(), p.n_cells());
  return summary;
}

}  // namespace vbi
