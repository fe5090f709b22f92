#include "vbi/io/ensemble_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vbi/analysis/ensemble_summary.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/version.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/parameters.hpp"

namespace vbi {
namespace {

using json = nlohmann::ordered_json;

std::string number(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

/// NaN-safe JSON number (JSON has no NaN).
json value(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

}  // namespace

std::string ensemble_plan_json(const Config& config) {
  json j;
  for (const auto& [key, v] : resolved_keys(config)) j[key] = v;
  return j.dump(2) + "\n";
}

std::string write_ensemble_outputs(const std::string& folder, const Ensemble& e,
                                   const std::vector<SampleResult>& results, double wall_time_s) {
  const EnsemblePlan& p = e.plan();
  const std::filesystem::path dir(folder);
  const std::size_t n_signals = p.signals.size();

  // samples.csv
  std::string csv = "index,vehicle,road_class,damping_ratio,speed,seed,status";
  for (const auto& s : p.signals) csv += "," + s + "_band_power";
  for (const auto& s : p.signals) csv += "," + s + "_rms";
  csv += ",message\n";
  for (const SampleResult& r : results) {
    const SampleSpec s = e.sample(r.index);
    csv += std::to_string(r.index) + "," + p.vehicles[s.vehicle].name + "," +
           p.roads[s.road].label + "," + number(p.damping_ratios[s.damping]) + "," +
           number(r.driven_speed) + "," + std::to_string(s.road_seed) + "," + to_string(r.status);
    for (double v : r.band_power) csv += "," + number(v);
    for (double v : r.rms) csv += "," + number(v);
    csv += "," + csv_text(r.message) + "\n";
  }
  write_file_atomically((dir / "samples.csv").string(), csv);

  const EnsembleSummary summary = summarize(e, results);

  // psd_<signal>.csv
  const std::vector<double>& f = e.frequency_grid();
  for (std::size_t k = 0; k < n_signals; ++k) {
    if (summary.psd[k].empty()) continue;
    std::vector<std::string> columns{"frequency_hz"};
    std::vector<const std::vector<double>*> data{&f};
    for (const PsdQuantiles& q : summary.psd[k]) {
      const std::string prefix = q.group + "_zeta_" + number(q.damping_ratio) + "_";
      for (const char* stat : {"mean", "p05", "p50", "p95"}) columns.push_back(prefix + stat);
      data.push_back(&q.mean);
      data.push_back(&q.p05);
      data.push_back(&q.p50);
      data.push_back(&q.p95);
    }
    HistoryTable table(columns, f.size());
    for (std::size_t b = 0; b < f.size(); ++b) {
      double* row = table.append_row();
      for (std::size_t c = 0; c < data.size(); ++c) row[c] = (*data[c])[b];
    }
    write_csv(table, (dir / ("psd_" + p.signals[k] + ".csv")).string());
  }

  // summary.json
  json out;
  out["program"] = "vbi";
  out["version"] = version_string;
  out["n_samples_planned"] = summary.n_planned;
  out["n_samples_done"] = summary.n_done;
  out["n_samples_ok"] = summary.n_ok;
  out["n_samples_failed"] = summary.n_failed;
  out["wall_time_s"] = wall_time_s;
  out["f1_hz"] = summary.f1_hz;
  out["band_hz"] = {summary.band.low_hz, summary.band.high_hz};
  out["detectable_auc"] = summary.detectable_auc;
  out["indicator"] =
      "band power: PSD integrated over f1 +- band_half_width; a damping increase should lower it";
  json groups = json::array();
  for (const GroupSummary& g : summary.groups) {
    json group;
    group["group"] = g.label;
    json signals = json::object();
    for (const SignalSummary& s : g.signals) {
      json levels = json::array();
      for (const LevelSummary& l : s.levels) {
        json level;
        level["damping_ratio"] = l.damping_ratio;
        level["n_ok"] = l.n_ok;
        level["band_power_median"] = value(l.band_power_median);
        level["band_power_p05"] = value(l.band_power_p05);
        level["band_power_p95"] = value(l.band_power_p95);
        if (!l.is_reference) {
          level["auc"] = value(l.auc);
          level["paired_fraction"] = value(l.paired_fraction);
          level["effect_size_log10"] = value(l.effect_size_log10);
        }
        levels.push_back(level);
      }
      signals[s.signal] = {
          {"levels", levels},
          {"smallest_detectable_change",
           s.smallest_detectable_change ? json(*s.smallest_detectable_change) : json(nullptr)}};
    }
    group["signals"] = signals;
    groups.push_back(group);
  }
  out["groups"] = groups;
  const std::string text = out.dump(2) + "\n";
  write_file_atomically((dir / "summary.json").string(), text);
  return text;
}

}  // namespace vbi
