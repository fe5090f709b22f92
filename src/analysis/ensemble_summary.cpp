#include "vbi/analysis/ensemble_summary.hpp"

#include <cmath>
#include <map>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"

namespace vbi {

std::string group_label(const EnsemblePlan& p, const SampleSpec& s) {
  return p.vehicles[s.vehicle].name + "_" + p.roads[s.road].label + "_v" +
         format_number(p.speeds[s.speed]);
}

EnsembleSummary summarize(const Ensemble& e, const std::vector<SampleResult>& results) {
  const EnsemblePlan& p = e.plan();
  const std::size_t n_signals = p.signals.size();
  const std::size_t n_levels = p.damping_ratios.size();
  EnsembleSummary summary;
  summary.n_planned = p.n_samples();
  summary.n_done = results.size();
  for (const auto& r : results) (r.status == SampleStatus::ok ? summary.n_ok : summary.n_failed)++;
  summary.f1_hz = e.f1_hz();
  summary.band = e.band();

  // Groups (vehicle, road, speed) in plan order; per group, signal, level: the samples' values.
  struct Cell {
    std::vector<double> band_power;  // by profile index (NaN if failed)
    std::vector<const std::vector<double>*> psd;
  };
  std::map<std::size_t, std::string> group_names;               // group key -> label
  std::map<std::size_t, std::vector<std::vector<Cell>>> cells;  // group -> signal -> level
  for (const SampleResult& r : results) {
    const SampleSpec s = e.sample(r.index);
    const std::size_t g = (s.vehicle * p.roads.size() + s.road) * p.speeds.size() + s.speed;
    group_names[g] = group_label(p, s);
    auto& by_signal = cells[g];
    if (by_signal.empty()) by_signal.assign(n_signals, std::vector<Cell>(n_levels));
    for (std::size_t k = 0; k < n_signals; ++k) {
      if (!e.applies(k, s.vehicle)) continue;
      Cell& c = by_signal[k][s.damping];
      c.band_power.resize(p.n_profiles, std::nan(""));
      if (r.status == SampleStatus::ok) {
        c.band_power[s.profile] = r.band_power[k];
        c.psd.push_back(&r.psd[k]);
      }
    }
  }

  const std::size_t n_bins = e.frequency_grid().size();
  summary.psd.assign(n_signals, {});
  for (std::size_t k = 0; k < n_signals; ++k) {
    for (const auto& [g, by_signal] : cells) {
      for (std::size_t l = 0; l < n_levels; ++l) {
        const Cell& c = by_signal[k][l];
        if (c.psd.empty()) continue;
        PsdQuantiles q;
        q.group = group_names[g];
        q.damping_ratio = p.damping_ratios[l];
        q.mean.resize(n_bins);
        q.p05.resize(n_bins);
        q.p50.resize(n_bins);
        q.p95.resize(n_bins);
        for (std::size_t b = 0; b < n_bins; ++b) {
          std::vector<double> values;
          for (const auto* spectrum : c.psd) values.push_back((*spectrum)[b]);
          double sum = 0;
          for (double v : values) sum += v;
          q.mean[b] = sum / static_cast<double>(values.size());
          q.p05[b] = percentile(values, 5);
          q.p50[b] = percentile(values, 50);
          q.p95[b] = percentile(values, 95);
        }
        summary.psd[k].push_back(std::move(q));
      }
    }
  }

  for (const auto& [g, by_signal] : cells) {
    GroupSummary group;
    group.label = group_names[g];
    for (std::size_t k = 0; k < n_signals; ++k) {
      const Cell& reference = by_signal[k][0];
      if (reference.band_power.empty()) continue;
      SignalSummary signal;
      signal.signal = p.signals[k];
      for (std::size_t l = 0; l < n_levels; ++l) {
        const Cell& c = by_signal[k][l];
        if (c.band_power.empty()) continue;
        LevelSummary level;
        level.damping_ratio = p.damping_ratios[l];
        for (double v : c.band_power) level.n_ok += std::isfinite(v) ? 1 : 0;
        level.band_power_median = percentile(c.band_power, 50);
        level.band_power_p05 = percentile(c.band_power, 5);
        level.band_power_p95 = percentile(c.band_power, 95);
        level.is_reference = l == 0;
        if (l > 0) {
          level.auc = roc_auc_decrease(reference.band_power, c.band_power);
          level.paired_fraction = paired_fraction_decrease(reference.band_power, c.band_power);
          level.effect_size_log10 = effect_size_log(reference.band_power, c.band_power);
          if (!signal.smallest_detectable_change && std::isfinite(level.auc) &&
              level.auc >= summary.detectable_auc)
            signal.smallest_detectable_change = p.damping_ratios[l] - p.damping_ratios[0];
        }
        signal.levels.push_back(level);
      }
      group.signals.push_back(std::move(signal));
    }
    summary.groups.push_back(std::move(group));
  }
  return summary;
}

}  // namespace vbi
