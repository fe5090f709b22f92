#include "vbi/io/ensemble_output.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vbi/analysis/detectability.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/version.hpp"
#include "vbi/io/history_table.hpp"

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

std::string group_label(const Ensemble& e, const SampleSpec& s) {
  const EnsemblePlan& p = e.plan();
  return p.vehicles[s.vehicle] + "_" + p.road_classes[s.road_class] + "_v" +
         number(p.speeds[s.speed]);
}

}  // namespace

std::string ensemble_plan_json(const Config& config) {
  json j;
  for (const auto& [key, v] : config.resolved()) j[key] = v;
  return j.dump(2) + "\n";
}

std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       std::size_t n_signals) {
  const std::filesystem::path dir(folder);
  std::ifstream plan(dir / "plan.json");
  if (!plan) throw InputError("--resume", folder, "holds no plan.json: nothing to resume");
  std::stringstream text;
  text << plan.rdbuf();
  if (json::parse(text.str(), nullptr, false) != json::parse(plan_json))
    throw InputError("--resume", folder,
                     "holds an ensemble of another plan (plan.json differs from these keys)");
  std::vector<SampleResult> done;
  std::ifstream journal(dir / "journal.jsonl");
  std::string line;
  while (std::getline(journal, line)) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded()) break;  // a line cut by a kill: that sample is simply redone
    SampleResult r;
    r.index = j["index"].get<std::size_t>();
    r.status = j["status"].get<std::string>();
    r.message = j["message"].get<std::string>();
    r.speed = j["speed"].get<double>();
    r.band_power.assign(n_signals, std::nan(""));
    r.rms.assign(n_signals, std::nan(""));
    r.psd.assign(n_signals, {});
    for (std::size_t k = 0; k < n_signals && k < j["band_power"].size(); ++k) {
      if (!j["band_power"][k].is_null()) r.band_power[k] = j["band_power"][k].get<double>();
      if (!j["rms"][k].is_null()) r.rms[k] = j["rms"][k].get<double>();
      r.psd[k] = j["psd"][k].get<std::vector<double>>();
    }
    done.push_back(std::move(r));
  }
  return done;
}

void append_journal(const std::string& folder, const std::vector<SampleResult>& results) {
  std::ofstream out(std::filesystem::path(folder) / "journal.jsonl", std::ios::app);
  for (const SampleResult& r : results) {
    if (r.status == "pending") continue;
    json j;
    j["index"] = r.index;
    j["status"] = r.status;
    j["message"] = r.message;
    j["speed"] = r.speed;
    json bp = json::array(), rms = json::array(), psd = json::array();
    for (std::size_t k = 0; k < r.band_power.size(); ++k) {
      bp.push_back(value(r.band_power[k]));
      rms.push_back(value(r.rms[k]));
      psd.push_back(r.psd[k]);
    }
    j["band_power"] = bp;
    j["rms"] = rms;
    j["psd"] = psd;
    out << j.dump() << "\n";
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot append to " + folder + "/journal.jsonl");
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
    csv += std::to_string(r.index) + "," + p.vehicles[s.vehicle] + "," +
           p.road_classes[s.road_class] + "," + number(p.damping_ratios[s.damping]) + "," +
           number(r.speed) + "," + std::to_string(s.road_seed) + "," + r.status;
    for (double v : r.band_power) csv += "," + number(v);
    for (double v : r.rms) csv += "," + number(v);
    csv += "," + csv_text(r.message) + "\n";
  }
  write_file_atomically((dir / "samples.csv").string(), csv);

  // Groups (vehicle, class, speed) in plan order; per group, signal, level: the samples' values.
  struct Cell {
    std::vector<double> band_power;  // by profile index (NaN if failed)
    std::vector<const std::vector<double>*> psd;
  };
  std::map<std::size_t, std::string> group_names;               // group key -> label
  std::map<std::size_t, std::vector<std::vector<Cell>>> cells;  // group -> signal -> level
  for (const SampleResult& r : results) {
    const SampleSpec s = e.sample(r.index);
    const std::size_t g =
        (s.vehicle * p.road_classes.size() + s.road_class) * p.speeds.size() + s.speed;
    group_names[g] = group_label(e, s);
    auto& by_signal = cells[g];
    if (by_signal.empty()) by_signal.assign(n_signals, std::vector<Cell>(p.damping_ratios.size()));
    for (std::size_t k = 0; k < n_signals; ++k) {
      if (!e.applies(k, s.vehicle)) continue;
      Cell& c = by_signal[k][s.damping];
      c.band_power.resize(p.n_profiles, std::nan(""));
      if (r.status == "ok") {
        c.band_power[s.profile] = r.band_power[k];
        c.psd.push_back(&r.psd[k]);
      }
    }
  }

  // psd_<signal>.csv
  const std::vector<double> f = e.frequency_grid();
  for (std::size_t k = 0; k < n_signals; ++k) {
    std::vector<std::string> columns{"frequency_hz"};
    std::vector<std::vector<double>> data{f};
    for (const auto& [g, by_signal] : cells) {
      for (std::size_t l = 0; l < p.damping_ratios.size(); ++l) {
        const Cell& c = by_signal[k][l];
        if (c.psd.empty()) continue;
        const std::string prefix = group_names[g] + "_zeta_" + number(p.damping_ratios[l]) + "_";
        std::vector<double> mean(f.size()), p05(f.size()), p50(f.size()), p95(f.size());
        for (std::size_t b = 0; b < f.size(); ++b) {
          std::vector<double> values;
          for (const auto* spectrum : c.psd) values.push_back((*spectrum)[b]);
          double sum = 0;
          for (double v : values) sum += v;
          mean[b] = sum / static_cast<double>(values.size());
          p05[b] = percentile(values, 5);
          p50[b] = percentile(values, 50);
          p95[b] = percentile(values, 95);
        }
        for (const char* stat : {"mean", "p05", "p50", "p95"}) columns.push_back(prefix + stat);
        data.push_back(mean);
        data.push_back(p05);
        data.push_back(p50);
        data.push_back(p95);
      }
    }
    if (columns.size() == 1) continue;
    HistoryTable table(columns, f.size());
    for (std::size_t b = 0; b < f.size(); ++b) {
      double* row = table.append_row();
      for (std::size_t c = 0; c < data.size(); ++c) row[c] = data[c][b];
    }
    write_csv(table, (dir / ("psd_" + p.signals[k] + ".csv")).string());
  }

  // summary.json
  json summary;
  summary["program"] = "vbi";
  summary["version"] = version_string;
  summary["n_samples_planned"] = p.n_samples();
  std::size_t ok = 0, failed = 0;
  for (const auto& r : results) (r.status == "ok" ? ok : failed) += 1;
  summary["n_samples_done"] = results.size();
  summary["n_samples_ok"] = ok;
  summary["n_samples_failed"] = failed;
  summary["wall_time_s"] = wall_time_s;
  summary["f1_hz"] = e.f1_hz();
  summary["band_hz"] = {e.f1_hz() - e.psd_settings().band_half_width_hz,
                        e.f1_hz() + e.psd_settings().band_half_width_hz};
  summary["detectable_auc"] = 0.9;
  summary["indicator"] =
      "band power: PSD integrated over f1 +- band_half_width; a damping increase should lower it";
  json groups = json::array();
  for (const auto& [g, by_signal] : cells) {
    json group;
    group["group"] = group_names[g];
    json signals = json::object();
    for (std::size_t k = 0; k < n_signals; ++k) {
      const Cell& reference = by_signal[k][0];
      if (reference.band_power.empty()) continue;
      json levels = json::array();
      json smallest = nullptr;
      for (std::size_t l = 0; l < p.damping_ratios.size(); ++l) {
        const Cell& c = by_signal[k][l];
        if (c.band_power.empty()) continue;
        json level;
        level["damping_ratio"] = p.damping_ratios[l];
        std::size_t n_ok = 0;
        for (double v : c.band_power) n_ok += std::isfinite(v) ? 1 : 0;
        level["n_ok"] = n_ok;
        level["band_power_median"] = value(percentile(c.band_power, 50));
        level["band_power_p05"] = value(percentile(c.band_power, 5));
        level["band_power_p95"] = value(percentile(c.band_power, 95));
        if (l > 0) {
          const double auc = roc_auc_decrease(reference.band_power, c.band_power);
          level["auc"] = value(auc);
          level["paired_fraction"] =
              value(paired_fraction_decrease(reference.band_power, c.band_power));
          level["effect_size_log10"] = value(effect_size_log(reference.band_power, c.band_power));
          if (smallest.is_null() && std::isfinite(auc) && auc >= 0.9)
            smallest = p.damping_ratios[l] - p.damping_ratios[0];
        }
        levels.push_back(level);
      }
      signals[p.signals[k]] = {{"levels", levels}, {"smallest_detectable_change", smallest}};
    }
    group["signals"] = signals;
    groups.push_back(group);
  }
  summary["groups"] = groups;
  const std::string text = summary.dump(2) + "\n";
  write_file_atomically((dir / "summary.json").string(), text);
  return text;
}

}  // namespace vbi
