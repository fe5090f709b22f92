#include "vbi/io/ensemble_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cstring>
#include <iterator>
#include <limits>
#include <cmath>
#include <filesystem>
#include <fstream>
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

namespace {

/// JSON has no NaN or infinity: the journal writes them as the strings "nan", "inf", "-inf" so
/// that every value reads back as it was.
json journal_number(double x) {
  if (std::isfinite(x)) return json(x);
  return json(std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf"));
}

bool read_journal_number(const json& j, double& x) {
  if (j.is_number()) {
    x = j.get<double>();
    return true;
  }
  if (!j.is_string()) return false;
  const std::string s = j.get<std::string>();
  if (s == "nan") x = std::nan("");
  else if (s == "inf") x = std::numeric_limits<double>::infinity();
  else if (s == "-inf") x = -std::numeric_limits<double>::infinity();
  else return false;
  return true;
}

/// One journal line as a result, or false if the line is not a valid record of this plan.
bool parse_journal_line(const std::string& line, const JournalShape& shape, SampleResult& r) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  const auto field = [&](const char* name) -> const json* {
    const auto it = j.find(name);
    return it == j.end() ? nullptr : &*it;
  };
  const json *index = field("index"), *status = field("status"), *message = field("message"),
             *speed = field("speed"), *bp = field("band_power"), *rms = field("rms"),
             *psd = field("psd");
  if (!index || !index->is_number_unsigned() || !status || !status->is_string() || !message ||
      !message->is_string() || !speed || !bp || !bp->is_array() || !rms || !rms->is_array() ||
      !psd || !psd->is_array())
    return false;
  r.index = index->get<std::size_t>();
  if (r.index >= shape.n_samples) return false;
  const std::string s = status->get<std::string>();
  if (s != "ok" && s != "failed") return false;
  r.status = s == "ok" ? SampleStatus::ok : SampleStatus::failed;
  r.message = message->get<std::string>();
  if (!read_journal_number(*speed, r.driven_speed)) return false;
  const std::size_t n = shape.n_signals;
  if (bp->size() != n || rms->size() != n || psd->size() != n) return false;
  r.band_power.assign(n, 0.0);
  r.rms.assign(n, 0.0);
  r.psd.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    if (!read_journal_number((*bp)[k], r.band_power[k]) ||
        !read_journal_number((*rms)[k], r.rms[k]) || !(*psd)[k].is_array())
      return false;
    const json& spectrum = (*psd)[k];
    if (!spectrum.empty() && spectrum.size() != shape.n_bins) return false;
    r.psd[k].resize(spectrum.size());
    for (std::size_t b = 0; b < spectrum.size(); ++b)
      if (!read_journal_number(spectrum[b], r.psd[k][b])) return false;
  }
  return true;
}

}  // namespace

std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       const JournalShape& shape) {
  const std::filesystem::path dir(folder);
  std::ifstream plan(dir / "plan.json");
  if (!plan) throw InputError("--resume", folder, "holds no plan.json: nothing to resume");
  std::stringstream text;
  text << plan.rdbuf();
  // Parsed strictly: an empty or garbage plan.json is no plan, not "not unequal" to this one.
  const json found = json::parse(text.str(), nullptr, false);
  if (found.is_discarded() || !found.is_object())
    throw InputError("--resume", folder, "its plan.json is not a valid plan (empty or damaged)");
  if (found != json::parse(plan_json))
    throw InputError("--resume", folder,
                     "holds an ensemble of another plan (plan.json differs from these keys)");

  const std::filesystem::path journal_path = dir / "journal.jsonl";
  std::ifstream journal(journal_path, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(journal)), std::istreambuf_iterator<char>());
  // A last line cut by a kill is cut back, so that the next append starts a line of its own.
  const std::size_t complete = content.rfind('\n') == std::string::npos ? 0 : content.rfind('\n') + 1;
  if (complete < content.size()) {
    std::error_code ec;
    std::filesystem::resize_file(journal_path, complete, ec);
    if (ec) throw InputError("--resume", folder, "cannot repair journal.jsonl: " + ec.message());
    content.resize(complete);
  }
  std::vector<SampleResult> done;
  std::vector<bool> seen(shape.n_samples, false);
  std::istringstream lines(content);
  std::string line;
  while (std::getline(lines, line)) {
    SampleResult r;
    // An invalid line (tampered, another plan's) or a repeated index is skipped: that sample is
    // simply run again, and the rest of the journal still counts.
    if (!parse_journal_line(line, shape, r) || seen[r.index]) continue;
    seen[r.index] = true;
    done.push_back(std::move(r));
  }
  return done;
}

void append_journal(const std::string& folder, const std::vector<SampleResult>& results) {
  std::string text;
  for (const SampleResult& r : results) {
    if (r.status == SampleStatus::pending) continue;
    json j;
    j["index"] = r.index;
    j["status"] = to_string(r.status);
    j["message"] = r.message;
    j["speed"] = journal_number(r.driven_speed);
    json bp = json::array(), rms = json::array(), psd = json::array();
    for (std::size_t k = 0; k < r.band_power.size(); ++k) {
      bp.push_back(journal_number(r.band_power[k]));
      rms.push_back(journal_number(r.rms[k]));
      json spectrum = json::array();
      for (double d : r.psd[k]) spectrum.push_back(journal_number(d));
      psd.push_back(spectrum);
    }
    j["band_power"] = bp;
    j["rms"] = rms;
    j["psd"] = psd;
    text += j.dump() + "\n";
  }
  const std::string path = (std::filesystem::path(folder) / "journal.jsonl").string();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, "", std::string("cannot append: ") + std::strerror(errno));
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(path, "", std::string("cannot append: ") + std::strerror(error));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // The journal is what --resume trusts: on disk before the next chunk starts.
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!synced) throw InputError(path, "", std::string("cannot write to disk: ") + std::strerror(error));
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
      signals[s.signal] = {{"levels", levels},
                           {"smallest_detectable_change",
                            s.smallest_detectable_change ? json(*s.smallest_detectable_change)
                                                         : json(nullptr)}};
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
