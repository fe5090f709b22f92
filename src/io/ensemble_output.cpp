#include "vbi/io/ensemble_output.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "vbi/analysis/study_answer.hpp"
#include "vbi/analysis/study_summary.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/core/version.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_manifest.hpp"

namespace vbi {
namespace {

using json = nlohmann::ordered_json;

std::string number(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[max_shortest_length];
  return std::string(buffer, write_shortest(buffer, x));
}

/// NaN-safe JSON number (JSON has no NaN).
json value(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

/// answer.csv: answer.md's pivot; a cell is the number of crossings or the verdict's name
/// (no_change, not_supported, beyond_plan, no_spread, too_few), empty where the indicator does
/// not apply.
std::string answer_csv(const StudyAnswer& answer) {
  std::string out = "indicator";
  for (const StudyAnswer::Column& c : answer.columns)
    out += "," + csv_text(c.group_label + " | " + c.level_label);
  out += "\n";
  for (std::size_t r = 0; r < answer.rows.size(); ++r) {
    out += answer.rows[r];
    for (const AnswerCell& cell : answer.cells[r]) {
      out += ",";
      if (!cell.present) continue;
      out += cell.verdict == PowerVerdict::detected ? std::to_string(cell.crossings_needed)
                                                    : std::string(to_string(cell.verdict));
    }
    out += "\n";
  }
  return out;
}

/// The road's label in a cell: its ISO class, or its profile kind.
std::string road_label(const RunSpec& p) {
  return p.road.profile == "iso8608" ? p.road.road_class : p.road.profile;
}

}  // namespace

std::string ensemble_plan_json(const Config& config) {
  json j;
  for (const auto& [key, v] : resolved_keys(config)) j[key] = v;
  // The open study sections are part of the plan too.
  for (const auto& [key, v] : config.given())
    if (is_open_study_key(key)) j[key] = v;
  return j.dump(2) + "\n";
}

std::vector<SampleColumn> sample_columns(const Study& study, const StudyInput& input,
                                         const std::vector<SampleResult>& results) {
  const StudyPlan& p = study.plan();
  const std::size_t n_signals = p.signals.size();
  const std::size_t n_ind = p.indicators.size();
  using Storage = SampleColumn::Storage;
  std::vector<SampleColumn> columns;
  const auto column = [&](const std::string& name, const std::string& unit, const std::string& type,
                          const std::string& meaning, Storage storage) {
    SampleColumn c;
    c.name = name;
    c.unit = unit;
    c.type = type;
    c.meaning = meaning;
    c.storage = storage;
    columns.push_back(std::move(c));
  };
  column("index", "", "integer", "global sample index (docs/interface.md: index layout)",
         Storage::integer);
  column("group", "", "integer", "the cell without its condition", Storage::integer);
  column("condition", "", "text", "condition level label (" + p.condition.key + ")", Storage::text);
  column("condition_value", "", as_number(p.condition.values.front()) ? "number" : "text",
         "the condition key's value", Storage::text);
  column("replicate", "", "integer", "road realisation, shared by a group's levels",
         Storage::integer);
  for (const StudyAxis& a : p.axes)
    column(a.key, "", as_number(a.values.front()) ? "number" : "text",
           "axis: the key's value in this cell", Storage::text);
  column("vehicle", "", "text", "vehicle.model of the cell", Storage::text);
  column("road_class", "", "text", "ISO 8608 class, or the road profile kind", Storage::text);
  column("road_seed", "", "integer", "road.seed of the cell + replicate", Storage::integer);
  column("speed_nominal", "m/s", "number", "vehicle.speed of the cell", Storage::number);
  column("speed_driven", "m/s", "number", "the speed driven (after any scatter)", Storage::number);
  column("study_seed", "", "integer",
         "every random stream is seeded by (study_seed, index, name of the draw)",
         Storage::integer);
  for (const StudyDraw& d : p.draws)
    column((d.additive ? "scattered_" : "drawn_") + d.key, "", "number",
           d.key + " drawn from " + d.distribution.describe() +
               (d.additive ? " about the cell's value" : ""),
           Storage::number);
  for (std::size_t j = 0; j < n_signals; ++j)
    for (std::size_t k = 0; k < n_ind; ++k)
      column(p.signals[j] + "_" + to_string(p.indicators[k]),
             indicator_unit(p.indicators[k], study.signal_unit(j)), "number",
             std::string(to_string(p.indicators[k])) + " of " + p.signals[j], Storage::number);
  column("status", "", "text", "ok or failed", Storage::text);
  column("message", "", "text", "why a sample failed", Storage::text);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const SampleResult& r : results) {
    const SampleCoordinates s = study.sample(r.index);
    const RunSpec& cp = input.cell_parameters[s.cell];
    std::size_t c = 0;
    const auto text = [&](const std::string& v) { columns[c++].texts.push_back(v); };
    const auto integer = [&](std::uint64_t v) { columns[c++].integers.push_back(v); };
    const auto numeric = [&](double v) { columns[c++].numbers.push_back(v); };
    integer(r.index);
    integer(s.group);
    text(p.condition.labels[s.level]);
    text(p.condition.values[s.level]);
    integer(s.replicate);
    for (std::size_t a = 0; a < p.axes.size(); ++a) text(p.axes[a].values[s.axis_levels[a]]);
    text(cp.vehicle.model);
    text(road_label(cp));
    integer(cp.road.iso.seed + s.replicate);
    numeric(cp.vehicle.motion.speed);
    numeric(r.driven_speed);
    integer(p.seed);
    for (std::size_t d = 0; d < p.draws.size(); ++d) numeric(d < r.draws.size() ? r.draws[d] : nan);
    for (double v : r.indicators) numeric(v);
    text(to_string(r.status));
    text(r.message);
  }
  return columns;
}

std::string summary_json(const Study& study, const StudySummary& summary) {
  const StudyPlan& p = study.plan();
  json out;
  out["program"] = "vbi";
  out["version"] = version_string;
  out["n_samples_planned"] = summary.n_planned;
  out["n_samples_done"] = summary.n_done;
  out["n_samples_ok"] = summary.n_ok;
  out["n_samples_failed"] = summary.n_failed;
  out["condition"] = {
      {"key", p.condition.key}, {"values", p.condition.values}, {"labels", p.condition.labels}};
  // What each level damages (in the first group's cells): the elements a range really reaches.
  json damage = json::array();
  for (std::size_t l = 0; l < p.n_levels(); ++l)
    damage.push_back(json::parse(damage_json(study.cell_scenario(l).beam)));
  out["condition"]["damage"] = damage;
  out["axes"] = json::array();
  for (const StudyAxis& a : p.axes) out["axes"].push_back({{"key", a.key}, {"values", a.values}});
  out["replicates"] = p.replicates;
  out["target_auc"] = p.power.target_auc;
  out["false_detection"] = p.power.false_detection;
  out["false_alarm_rate"] = p.power.false_alarm_rate;
  out["crossings"] = p.power.crossings;
  out["auc"] =
      "auc: P(indicator at the level > at the reference) + ties/2 over all pairs (Mann-Whitney, "
      "one crossing, directional) with DeLong's interval; effect_size: (mean change) / sqrt(var "
      "reference + var level), paired over the replicates, with its interval; power[n].auc: "
      "Phi(sqrt(n) |effect_size|), the two-sided AUC of the mean over n crossings (in [0.5, 1]), "
      "null where n is more than the replicates support; crossings_needed: the smallest "
      "supported n whose lower bound reaches target_auc, a statement wrong with probability <= "
      "false_detection (docs/theory.md section 9); verdict says why there is none";
  json groups = json::array();
  for (const GroupSummary& g : summary.groups) {
    json group;
    group["group"] = g.group;
    group["label"] = g.label;
    group["reference_f1_hz"] = g.reference_f1_hz;
    group["band_hz"] = {g.band.low_hz, g.band.high_hz};
    group["search_band_hz"] = {g.search_band.low_hz, g.search_band.high_hz};
    json indicators = json::object();
    for (const IndicatorSummary& ind : g.indicators) {
      json levels = json::array();
      for (const LevelSummary& l : ind.levels) {
        json level;
        level["condition"] = l.label;
        level["change"] = l.change ? json(*l.change) : json(nullptr);
        level["n_ok"] = l.n_ok;
        level["median"] = value(l.median);
        level["p05"] = value(l.p05);
        level["p95"] = value(l.p95);
        if (!l.is_reference) {
          const PowerAnalysis& pa = l.power;
          level["n_pairs"] = pa.n_reference;
          level["auc"] = value(pa.auc_rank);
          level["auc_ci"] = {value(pa.auc_rank_low), value(pa.auc_rank_high)};
          level["mean_change"] = value(pa.mean_change);
          level["mean_change_ci"] = {value(pa.mean_change_low), value(pa.mean_change_high)};
          level["effect_size"] = value(pa.effect);
          level["effect_size_ci"] = {value(pa.effect_low), value(pa.effect_high)};
          level["direction"] = pa.direction;
          level["paired_fraction_increase"] = value(l.paired_fraction_increase);
          level["supported_crossings"] =
              std::isinf(pa.supported_crossings) ? json("any") : value(pa.supported_crossings);
          level["crossings_needed"] =
              pa.crossings_needed ? json(*pa.crossings_needed) : json(nullptr);
          level["verdict"] = to_string(pa.verdict);
          level["answer"] = verdict_text(pa, power_options(p.power));
          level["crossings_estimate"] = std::isinf(pa.crossings_estimate)
                                            ? json("inf")
                                            : value(pa.crossings_estimate);
          level["replicates_needed"] =
              pa.replicates_needed ? json(*pa.replicates_needed) : json(nullptr);
          json points = json::array();
          for (const PowerPoint& pt : pa.points)
            points.push_back(
                {{"n_crossings", pt.n_crossings},
                 {"supported", pt.supported},
                 {"auc", value(pt.auc)},
                 {"auc_ci", {value(pt.auc_low), value(pt.auc_high)}},
                 {"detection_rate", value(pt.detection_rate)},
                 {"detection_ci", {value(pt.detection_low), value(pt.detection_high)}}});
          level["power"] = points;
        }
        levels.push_back(level);
      }
      indicators[ind.name] = {
          {"unit", ind.unit},
          {"levels", levels},
          {"first_detected_level", ind.first_detected_level
                                       ? json(p.condition.labels[*ind.first_detected_level])
                                       : json(nullptr)}};
    }
    group["indicators"] = indicators;
    groups.push_back(group);
  }
  out["groups"] = groups;
  return out.dump(2) + "\n";
}

namespace {

/// The CSV rows of `columns` (as sample_columns made them for n_rows results).
void append_csv_rows(const std::vector<SampleColumn>& columns, std::size_t n_rows,
                     std::string& csv) {
  for (std::size_t r = 0; r < n_rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) csv += ",";
      const SampleColumn& col = columns[c];
      switch (col.storage) {
        case SampleColumn::Storage::text:
          csv += csv_text(col.texts[r]);
          break;
        case SampleColumn::Storage::integer:
          csv += std::to_string(col.integers[r]);
          break;
        case SampleColumn::Storage::number:
          csv += number(col.numbers[r]);
          break;
      }
    }
    csv += "\n";
  }
}

}  // namespace

StudyOutputTexts write_study_outputs(const std::string& folder, const Study& study,
                                const StudyInput& input, const StudyTable& table,
                                const SpectrumFetch& fetch, int n_threads,
                                const ProgressCallback& progress) {
  const StudyPlan& p = study.plan();
  const std::filesystem::path dir(folder);
  OutputFiles files;

  // samples.csv and its units; the rows streamed in index order, a batch at a time.
  const std::vector<SampleColumn> header = sample_columns(study, input, {});
  json units = json::object();
  std::string head;
  for (std::size_t c = 0; c < header.size(); ++c) {
    units[header[c].name] = {
        {"unit", header[c].unit}, {"type", header[c].type}, {"meaning", header[c].meaning}};
    head += (c ? "," : "") + header[c].name;
  }
  head += "\n";
  files.add_streamed((dir / "samples.csv").string(),
                     [&](const std::function<void(const std::string&)>& write) {
                       write(head);
                       std::vector<SampleResult> batch;
                       std::string csv;
                       const auto flush = [&] {
                         csv.clear();
                         append_csv_rows(sample_columns(study, input, batch), batch.size(), csv);
                         write(csv);
                         batch.clear();
                       };
                       for (std::size_t i = 0; i < table.n_samples(); ++i) {
                         if (!table.done(i)) continue;
                         batch.push_back(table.result(i));
                         if (batch.size() == 4096) {
                           flush();
                           if (progress) progress("samples.csv", i, table.n_samples());
                         }
                       }
                       flush();
                       if (progress)
                         progress("samples.csv", table.n_samples(), table.n_samples());
                     });
  files.add_text((dir / "samples.units.json").string(), units.dump(2) + "\n");

  const StudySummary summary = summarize(study, table, fetch, n_threads, progress);

  // spectra.csv, long form.
  const std::vector<double>& f = study.frequency_grid();
  std::string spectra = "group,condition,signal,frequency_hz,mean,p05,p50,p95\n";
  for (const PsdQuantiles& q : summary.psd)
    for (std::size_t b = 0; b < f.size(); ++b)
      spectra += std::to_string(q.group) + "," + csv_text(p.condition.labels[q.level]) + "," +
                 p.signals[q.signal] + "," + number(f[b]) + "," + number(q.mean[b]) + "," +
                 number(q.p05[b]) + "," + number(q.p50[b]) + "," + number(q.p95[b]) + "\n";
  files.add_text((dir / "spectra.csv").string(), spectra);

  // power.csv, long form.
  std::string power =
      "group,signal,indicator,condition,change,n_crossings,auc,auc_low,auc_high,detection_rate,"
      "detection_low,detection_high,supported\n";
  for (const GroupSummary& g : summary.groups)
    for (const IndicatorSummary& ind : g.indicators)
      for (const LevelSummary& l : ind.levels) {
        if (l.is_reference) continue;
        for (const PowerPoint& pt : l.power.points)
          power += std::to_string(g.group) + "," + p.signals[ind.signal] + "," +
                   to_string(ind.indicator) + "," + csv_text(l.label) + "," +
                   (l.change ? number(*l.change) : std::string()) + "," +
                   std::to_string(pt.n_crossings) + "," + number(pt.auc) + "," +
                   number(pt.auc_low) + "," + number(pt.auc_high) + "," +
                   number(pt.detection_rate) + "," + number(pt.detection_low) + "," +
                   number(pt.detection_high) + "," + (pt.supported ? "1" : "0") + "\n";
      }
  files.add_text((dir / "power.csv").string(), power);
  StudyOutputTexts texts;
  texts.summary_json = summary_json(study, summary);
  files.add_text((dir / "summary.json").string(), texts.summary_json);
  const StudyAnswer answer = study_answer(p, summary);
  texts.answer_markdown = answer_markdown(p, answer);
  files.add_text((dir / "answer.md").string(), texts.answer_markdown);
  files.add_text((dir / "answer.csv").string(), answer_csv(answer));
  files.commit();
  return texts;
}

}  // namespace vbi
