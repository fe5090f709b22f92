#include "vbi/analysis/study_summary.hpp"

#include <omp.h>

#include <cmath>
#include <limits>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/random.hpp"

namespace vbi {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

StudySummary summarize(const Study& study, const std::vector<SampleResult>& results,
                       int n_threads) {
  const StudyPlan& p = study.plan();
  const std::size_t n_signals = p.signals.size();
  const std::size_t n_ind = p.indicators.size();
  const std::size_t n_columns = n_signals * n_ind;
  const std::size_t n_levels = p.n_levels();
  StudySummary summary;
  summary.n_planned = p.n_samples();
  summary.n_done = results.size();
  for (const auto& r : results) (r.status == SampleStatus::ok ? summary.n_ok : summary.n_failed)++;

  // By cell, column and replicate: the indicator values (NaN where not done or failed).
  std::vector<std::vector<std::vector<double>>> values(p.n_cells());
  std::vector<std::vector<std::vector<const std::vector<double>*>>> spectra(p.n_cells());
  std::vector<bool> group_seen(p.n_groups(), false);
  for (const SampleResult& r : results) {
    const SampleCoordinates s = study.sample(r.index);
    group_seen[s.group] = true;
    auto& cell = values[s.cell];
    if (cell.empty()) {
      cell.assign(n_columns, std::vector<double>(p.replicates, nan));
      spectra[s.cell].assign(n_signals, {});
    }
    if (r.status != SampleStatus::ok) continue;
    for (std::size_t q = 0; q < n_columns; ++q) cell[q][s.replicate] = r.indicators[q];
    for (std::size_t j = 0; j < n_signals; ++j)
      if (!r.psd[j].empty()) spectra[s.cell][j].push_back(&r.psd[j]);
  }

  // The groups' indicator summaries; the power analyses are the work, run in parallel.
  struct Task {
    std::size_t group_slot, indicator_slot, level_slot;
    const std::vector<double>* reference;
    const std::vector<double>* changed;
    std::uint64_t seed;
  };
  std::vector<Task> tasks;
  for (std::size_t g = 0; g < p.n_groups(); ++g) {
    if (!group_seen[g]) continue;
    GroupSummary group;
    group.group = g;
    group.label = p.group_label(g);
    group.reference_f1_hz = study.reference_f1_hz(g);
    group.band = study.band(g);
    group.search_band = study.search_band(g);
    const std::size_t reference_cell = g * n_levels;
    for (std::size_t j = 0; j < n_signals; ++j) {
      if (!study.applies(j, reference_cell) || values[reference_cell].empty()) continue;
      for (std::size_t k = 0; k < n_ind; ++k) {
        const std::size_t q = j * n_ind + k;
        IndicatorSummary ind;
        ind.signal = j;
        ind.indicator = p.indicators[k];
        ind.name = p.signals[j] + "_" + to_string(p.indicators[k]);
        ind.unit = indicator_unit(p.indicators[k], study.signal_unit(j));
        const std::vector<double>& reference = values[reference_cell][q];
        for (std::size_t l = 0; l < n_levels; ++l) {
          const std::size_t cell = g * n_levels + l;
          if (values[cell].empty() || !study.applies(j, cell)) continue;
          const std::vector<double>& v = values[cell][q];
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
            tasks.push_back({summary.groups.size(), group.indicators.size(), ind.levels.size(),
                             &reference, &v, stream_seed(p.seed, cell * n_columns + q, "power")});
          }
          ind.levels.push_back(std::move(level));
        }
        group.indicators.push_back(std::move(ind));
      }
    }
    summary.groups.push_back(std::move(group));
  }
  std::vector<PowerAnalysis> powers(tasks.size());
  const int threads = n_threads > 0 ? n_threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic) num_threads(threads)
  for (long t = 0; t < static_cast<long>(tasks.size()); ++t) {
    const Task& task = tasks[static_cast<std::size_t>(t)];
    PowerAnalysisOptions options;
    options.crossings = p.power.crossings;
    options.target_auc = p.power.target_auc;
    options.false_alarm_rate = p.power.false_alarm_rate;
    options.bootstrap_resamples = p.power.bootstrap_resamples;
    options.seed = task.seed;
    powers[static_cast<std::size_t>(t)] = analyse_power(*task.reference, *task.changed, options);
  }
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const Task& task = tasks[t];
    IndicatorSummary& ind = summary.groups[task.group_slot].indicators[task.indicator_slot];
    ind.levels[task.level_slot].power = std::move(powers[t]);
  }
  for (GroupSummary& g : summary.groups)
    for (IndicatorSummary& ind : g.indicators)
      for (const LevelSummary& l : ind.levels)
        if (!l.is_reference && !ind.first_detected_level && std::isfinite(l.power.auc_two_sided) &&
            l.power.auc_two_sided >= p.power.target_auc)
          ind.first_detected_level = l.level;

  // PSD quantiles per group, level and signal over the replicates.
  const std::size_t n_bins = study.frequency_grid().size();
  for (std::size_t cell = 0; cell < p.n_cells(); ++cell) {
    if (spectra[cell].empty()) continue;
    for (std::size_t j = 0; j < n_signals; ++j) {
      const auto& list = spectra[cell][j];
      if (list.empty()) continue;
      PsdQuantiles q;
      q.group = cell / n_levels;
      q.level = cell % n_levels;
      q.signal = j;
      q.mean.resize(n_bins);
      q.p05.resize(n_bins);
      q.p50.resize(n_bins);
      q.p95.resize(n_bins);
      std::vector<double> column(list.size());
      for (std::size_t b = 0; b < n_bins; ++b) {
        double sum = 0;
        for (std::size_t i = 0; i < list.size(); ++i) sum += column[i] = (*list[i])[b];
        q.mean[b] = sum / static_cast<double>(list.size());
        q.p05[b] = percentile(column, 5);
        q.p50[b] = percentile(column, 50);
        q.p95[b] = percentile(column, 95);
      }
      summary.psd.push_back(std::move(q));
    }
  }
  return summary;
}

}  // namespace vbi
