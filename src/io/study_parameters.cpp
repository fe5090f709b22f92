// A study from the keys: the condition, the axes, the draws and the sensors, each checked where it
// is read (one line naming the key); then every cell's scenario made by setting the axis and
// condition keys on the given configuration, so that any declared key can be an axis.
#include "vbi/io/study_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "ensemble_shorthand.hpp"
#include "vbi/analysis/recorded_columns.hpp"
#include "vbi/analysis/run_estimate.hpp"
#include "vbi/core/number_format.hpp"

namespace vbi {
namespace {

/// Keys that configure the study itself (or its outputs), never an axis or a draw.
bool is_study_setting(const std::string& k) {
  for (const char* section : {"study.", "ensemble.", "psd.", "output."})
    if (k.rfind(section, 0) == 0) return true;
  return false;
}

bool is_declared(const std::string& k) { return parameter_info(k) != nullptr; }

/// The key an open entry `<prefix><key>` varies: declared, and a parameter of the crossing.
/// For a refused value of a study axis or condition over the one-value key `k`: that a value with
/// a comma in it is one level, and how levels are written.
std::string level_list_hint(const std::string& entry, const std::string& k,
                            const std::string& value) {
  if (value.find(',') == std::string::npos) return "";
  const ParameterInfo* info = parameter_info(k);
  if (!info || info->allowed.find("comma list") != std::string::npos) return "";
  return "; the levels of " + entry + " are separated by '|' (e.g. 10 | 15), not ','";
}

/// "; did you mean bridge.spans? (see vbi --help for the keys)" for a word that is not a key.
std::string nearest_keys_hint(const std::string& word) {
  return did_you_mean(word, declared_keys()) + " (see vbi --help for the keys)";
}

std::string varied_key(const std::string& entry, const std::string& prefix) {
  const std::string k = entry.substr(prefix.size());
  if (!is_declared(k))
    throw InputError(entry, "", "'" + k + "' is not a key" + nearest_keys_hint(k));
  if (is_study_setting(k))
    throw InputError(entry, "", "'" + k + "' sets up the study; it cannot vary within it");
  return k;
}

FrequencyBand parse_band(const std::string& k, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw InputError(k, text, "must be low:high in Hz, 0 <= low < high");
  const double low = parse_number(k, trim(text.substr(0, colon)));
  const double high = parse_number(k, trim(text.substr(colon + 1)));
  if (!(low >= 0 && low < high))
    throw InputError(k, text, "must be low:high in Hz, 0 <= low < high");
  return {low, high};
}

/// The road keys of `a` and `b` make the same road source (a measured file can be reused).
bool same_road_keys(const RunSpec& a, const RunSpec& b) {
  return a.road.profile == b.road.profile && a.road.file == b.road.file && a.road.iso.dx == b.road.iso.dx;
}

}  // namespace

std::vector<std::string> split_levels(const std::string& k, const std::string& text) {
  std::vector<std::string> values;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t bar = text.find('|', begin);
    const std::string value =
        trim(text.substr(begin, bar == std::string::npos ? bar : bar - begin));
    if (value.empty())
      throw InputError(k, text, "values are separated by |, and none may be empty");
    values.push_back(value);
    if (bar == std::string::npos) break;
    begin = bar + 1;
  }
  return values;
}

Distribution parse_distribution(const std::string& k, const std::string& text) {
  const std::string allowed =
      "must be normal(mean, sd), truncated_normal(mean, sd, low, high), uniform(low, high) or "
      "lognormal(mu, sigma)";
  const std::string t = trim(text);
  const auto open = t.find('(');
  if (open == std::string::npos || t.back() != ')') throw InputError(k, text, allowed);
  const std::string name = trim(t.substr(0, open));
  std::vector<double> args;
  for (const std::string& a : split_list(k, t.substr(open + 1, t.size() - open - 2)))
    args.push_back(parse_number(k, a));
  Distribution d;
  const std::map<std::string, std::pair<Distribution::Kind, std::size_t>> kinds{
      {"normal", {Distribution::Kind::normal, 2}},
      {"truncated_normal", {Distribution::Kind::truncated_normal, 4}},
      {"uniform", {Distribution::Kind::uniform, 2}},
      {"lognormal", {Distribution::Kind::lognormal, 2}}};
  const auto it = kinds.find(name);
  if (it == kinds.end() || args.size() != it->second.second) throw InputError(k, text, allowed);
  d.kind = it->second.first;
  d.a = args[0];
  d.b = args[1];
  if (args.size() == 4) {
    d.low = args[2];
    d.high = args[3];
  }
  const std::string problem = distribution_problem(d);
  if (!problem.empty()) throw InputError(k, text, problem);
  return d;
}

namespace {

/// A value typical of `d` (to check that the key takes such numbers before any sample runs).
double typical_value(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::uniform:
      return 0.5 * (d.a + d.b);
    case Distribution::Kind::lognormal:
      return std::exp(d.a);
    case Distribution::Kind::truncated_normal:
      return std::clamp(d.a, d.low, d.high);
    case Distribution::Kind::normal:
      return d.a;
  }
  return d.a;
}

/// The exact numbers of levels made from numbers (the ensemble.* shorthand's lists), by key and
/// level; a level not listed is read from its text.
using ExactLevels = std::map<std::string, std::map<std::size_t, double>>;

std::optional<double> exact_level(const ExactLevels& exact, const std::string& k, std::size_t i) {
  const auto found = exact.find(k);
  if (found == exact.end()) return std::nullopt;
  const auto level = found->second.find(i);
  if (level == found->second.end()) return std::nullopt;
  return level->second;
}

StudyCondition read_condition(const Config& config, const RunSpec& p, ExactLevels& exact) {
  StudyCondition c;
  std::string levels_key = "study.levels";  // the key the levels were written as
  if (const std::optional<ShorthandLevels> shorthand = shorthand_condition(p)) {
    if (config.has("study.levels") || config.has("study.labels"))
      throw InputError(config.has("study.levels") ? "study.levels" : "study.labels", "",
                       "needs study.condition (the key whose levels these are)");
    c.key = shorthand->key;
    c.values = shorthand->values;
    for (std::size_t i = 0; i < shorthand->exact.size(); ++i)
      if (shorthand->exact[i]) exact[c.key][i] = *shorthand->exact[i];
    levels_key = shorthand->written_as;
  } else {
    c.key = p.study.condition;
    if (!is_declared(c.key))
      throw InputError("study.condition", c.key, "is not a key" + nearest_keys_hint(c.key));
    if (is_study_setting(c.key))
      throw InputError("study.condition", c.key,
                       "sets up the study; the condition must be a parameter of the crossing");
    if (!config.has("study.levels"))
      throw InputError("study.levels", "",
                       "give the condition's levels, the reference first, e.g. none | "
                       "6.75:8.25:0.8");
    c.values = split_levels("study.levels", p.study.levels);
  }
  if (c.values.size() < 2)
    throw InputError(levels_key, c.values.front(),
                     "a condition needs at least two levels: the reference first, then the "
                     "changes to tell from it");
  c.labels = p.study.labels.empty() ? c.values : p.study.labels;
  if (c.labels.size() != c.values.size())
    throw InputError("study.labels", std::to_string(c.labels.size()) + " labels",
                     "give one label per level (" + std::to_string(c.values.size()) + ")");
  if (std::set<std::string>(c.labels.begin(), c.labels.end()).size() != c.labels.size())
    throw InputError(p.study.labels.empty() ? "study.levels" : "study.labels", "",
                     "two levels have the same label; give study.labels to tell them apart");
  // A numeric condition (a damping ratio, a modulus) is measured from the reference.
  std::vector<double> numbers;
  for (const std::string& v : c.values) {
    const std::optional<double> x = as_number(v);
    if (!x) break;
    numbers.push_back(*x);
  }
  if (numbers.size() == c.values.size())
    for (double x : numbers) c.change.push_back(x - numbers.front());
  return c;
}

std::vector<StudyAxis> read_axes(const Config& config, const RunSpec& p,
                                 const StudyCondition& condition, ExactLevels& exact) {
  std::vector<StudyAxis> axes;
  std::set<std::string> taken{condition.key};
  const auto add = [&](const std::string& entry, const std::string& k,
                       std::vector<std::string> values) {
    if (taken.count(k))
      throw InputError(entry, "", "'" + k + "' is already the condition or another axis");
    taken.insert(k);
    axes.push_back({k, std::move(values)});
  };
  std::set<std::string> user_axes;  // a study.axis entry replaces the shorthand's default axis
  for (const auto& [entry, text] : config.given())
    if (entry.rfind("study.axis.", 0) == 0)
      user_axes.insert(entry.substr(std::string("study.axis.").size()));
  for (const ShorthandLevels& axis : shorthand_axes(p, user_axes)) {
    for (std::size_t i = 0; i < axis.exact.size(); ++i)
      if (axis.exact[i]) exact[axis.key][i] = *axis.exact[i];
    add(axis.written_as, axis.key, axis.values);
  }
  for (const auto& [entry, text] : config.given()) {
    if (entry.rfind("study.axis.", 0) != 0) continue;
    add(entry, varied_key(entry, "study.axis."), split_levels(entry, text));
  }
  return axes;
}

std::map<std::string, NoiseSpec> read_noise(const Config& config, const RunSpec& p) {
  std::map<std::string, NoiseSpec> noise;
  for (const auto& [entry, text] : config.given()) {
    const bool rms = entry.rfind("study.noise.", 0) == 0;
    const bool density = entry.rfind("study.noise_density.", 0) == 0;
    if (!rms && !density) continue;
    const std::string name = entry.substr(
        std::string(rms ? "study.noise." : "study.noise_density.").size());
    const double value = parse_number(entry, text);
    if (!(value >= 0))
      throw InputError(entry, text,
                       rms ? "the noise RMS must be >= 0 [signal unit]"
                           : "the noise density must be >= 0 [signal unit/sqrt(Hz)]");
    NoiseSpec& n = noise[name];
    if ((rms && n.density > 0) || (density && n.rms > 0))
      throw InputError(entry, text, "give an RMS or a density for '" + name + "', not both");
    (rms ? n.rms : n.density) = value;
  }
  if (const Spelled<double> acc = acceleration_noise_of(p); acc.value > 0) {
    if (noise.count("acc"))
      throw InputError(acc.written_as, format_number(acc.value),
                       "is the shorthand of study.noise.acc; give one of them");
    noise["acc"].rms = acc.value;
  }
  return noise;
}

}  // namespace

namespace {

[[noreturn]] void throw_speed_profile_in_study(const VehicleMotion& motion) {
  throw InputError("vehicle.speed_profile", motion.profile->source(),
                   "a study or ensemble sets and draws vehicle.speed: its crossings run at "
                   "constant speed or acceleration (vehicle.speed_profile = none)");
}

/// Refuses an axis, condition or draw over a key that has no effect in any cell (a road class on
/// a smooth road, a traffic key without traffic): its levels would be copies of one another. A key
/// whose effect a draw decides (traffic.count drawn) is left alone: only a provable no-op is
/// refused. One line naming the entry, its value, and what to set.
void check_varied_keys_have_effect(const Config& config, const RunSpec& p,
                                   const std::vector<RunSpec>& cells, const StudyPlan& plan) {
  std::set<std::string> drawn;
  for (const StudyDraw& d : plan.draws) drawn.insert(d.key);
  const auto check = [&](const std::string& entry, const std::string& value, const std::string& k,
                         const std::string& way_out) {
    for (const std::string& decider : keys_deciding_effect(k))
      if (drawn.count(decider)) return;
    std::string why;
    for (const RunSpec& cp : cells) {
      why = key_without_effect(k, cp);
      if (why.empty()) return;  // it has an effect in this cell
    }
    if (cells.empty()) return;
    throw InputError(entry, value, k + " " + why + " or " + way_out);
  };
  if (!p.study.condition.empty())
    check("study.condition", p.study.condition, p.study.condition,
          "choose another condition");
  for (const auto& [entry, text] : config.given()) {
    for (const auto& [prefix, way_out] :
         {std::pair<const char*, const char*>{"study.axis.", "remove the axis"},
          {"study.draw.", "remove the draw"},
          {"study.scatter.", "remove the scatter"}})
      if (entry.rfind(prefix, 0) == 0)
        check(entry, text, entry.substr(std::string(prefix).size()), way_out);
  }
}

/// Refuses replicates that would be copies of one another: only the ISO 8608 road (seed +
/// replicate), the draws and the sensor noise (seeded by the sample index) differ between the
/// replicates of a cell (analysis/study.cpp).
void check_replicates_differ(const RunSpec& p, const std::vector<Scenario>& cells,
                             const StudyPlan& plan) {
  if (plan.replicates <= 1 || !plan.draws.empty()) return;
  for (const auto& [name, n] : plan.sensors.noise)
    if (n.rms > 0 || n.density > 0) return;
  for (const Scenario& s : cells)
    if (std::holds_alternative<Iso8608RoadSource>(s.road.source)) return;
  const std::string k = replicates_of(p).written_as;
  const std::string road = p.road.profile == "file" ? "a measured road" : "a smooth road";
  throw InputError(k, std::to_string(plan.replicates),
                   "every replicate would be identical: nothing random varies between them (" +
                       road + ", no draws, no noise); set " + k +
                       " = 1 for a deterministic grid, or give a random road (road.profile = "
                       "iso8608), a draw (study.draw.KEY) or sensor noise (study.noise.KIND)");
}

}  // namespace

namespace {

/// One key a cell sets: the study entry that sets it, the key, its value as written (the level's
/// label), and the exact number where the level was made as one (ensemble.speeds).
struct CellValue {
  std::string entry, key, text;
  std::optional<double> exact;
};

/// The keys of one cell: `base` (the configuration read once) with `values` set, a number key
/// by its number (no text round trip), any other by the level's text. A key that sets others as
/// it is read (bridge.table, bridge.preset: ParameterInfo::sets_other_keys) is read in the order a
/// configuration is: the given keys declared after it are set again, so that they still win.
RunSpec cell_with(const RunSpec& base, const Config& config,
                        const std::vector<CellValue>& values) {
  RunSpec cp = base;
  ParameterList list;
  declare_parameters(list, cp);
  const auto value_of = [&](const std::string& k) -> const CellValue* {
    for (const CellValue& v : values)
      if (v.key == k) return &v;
    return nullptr;
  };
  const auto set = [&](const CellValue& v) {
    const std::optional<double> number =
        !list.takes_number(v.key) ? std::nullopt : v.exact ? v.exact : as_finite_number(v.text);
    if (number)
      list.set_number(v.key, *number);
    else
      list.set(v.key, v.text);
  };
  bool reread = false;  // after a key that sets others: the given keys in declaration order
  for (const ParameterInfo& info : list.infos()) {
    if (const CellValue* v = value_of(info.key)) {
      set(*v);
      reread = reread || info.sets_other_keys;
    } else if (reread && config.has(info.key) && !is_study_setting(info.key)) {
      list.set(info.key, config.text(info.key));
    }
  }
  if (cp.vehicle.motion.profile) throw_speed_profile_in_study(cp.vehicle.motion);
  return cp;
}

/// Refuses, before any cell is built, a plan whose cells and bridges would not fit in
/// `max_memory_bytes` [B] (planning_bytes), naming the entry with the most values. The bridges
/// are counted as the cells that differ in a bridge key (an upper bound of the distinct ones),
/// each of the size of `base`'s.
void check_planning_fits(const RunSpec& p, const StudyPlan& plan, const Scenario& base,
                         double n_cells, double max_memory_bytes) {
  double structures = plan.condition.bridge_only ? static_cast<double>(plan.n_levels()) : 1.0;
  std::string entry = p.study.condition.empty() ? "ensemble.damping_ratios" : "study.levels";
  std::size_t most = plan.n_levels();
  for (const StudyAxis& a : plan.axes) {
    if (a.bridge_only) structures *= static_cast<double>(a.values.size());
    if (a.values.size() > most) {
      most = a.values.size();
      entry = "study.axis." + a.key;
    }
  }
  double bridge_bytes = 0.0;
  try {
    bridge_bytes = estimate_run(base).bridge_bytes;
  } catch (const SpecError&) {
    // A step the base's crossing refuses: each cell's own checks name it; its bridge is then
    // counted by the cells' check (check_study_fits).
  }
  const double bytes = planning_bytes(n_cells, structures, bridge_bytes);
  if (bytes <= max_memory_bytes) return;
  const auto gib = [](double b) { return format_number(std::round(b / (1u << 30) * 100) / 100); };
  throw InputError(entry, std::to_string(most) + " values",
                   "planning the study's " + std::to_string(static_cast<std::size_t>(n_cells)) +
                       " cells would need about " + gib(bytes) + " GiB (8 KiB a cell; " +
                       std::to_string(static_cast<std::size_t>(structures)) +
                       " bridges x " + format_number(std::round(bridge_bytes / 1024)) +
                       " KiB) before any crossing runs; the limit is " + gib(max_memory_bytes) +
                       " GiB (--max-memory): give fewer values or a smaller bridge, or raise "
                       "--max-memory");
}

/// `error` naming the study entry that set the refused value, if one of `values` did.
InputError naming_entry(const InputError& error, const std::vector<CellValue>& values) {
  for (const CellValue& v : values)
    if (error.key() == v.key)
      return InputError(v.entry, "", error.what() + level_list_hint(v.entry, v.key, v.text));
  return error;
}

}  // namespace

double planning_bytes(double cells, double structures, double bridge_bytes) {
  return 8192.0 * cells + structures * bridge_bytes;
}

StudyInput read_study(const Config& config, double max_memory_bytes) {
  StudyInput in;
  in.parameters = read_parameters(config);
  const RunSpec& p = in.parameters;
  if (p.vehicle.motion.profile) throw_speed_profile_in_study(p.vehicle.motion);
  StudyPlan& plan = in.plan;
ExactLevels exact;
  plan.condition = read_condition(config, p, exact);
  plan.axes = read_axes(config, p, plan.condition, exact);
  plan.condition.bridge_only = is_bridge_key(plan.condition.key);
  for (StudyAxis& a : plan.axes) a.bridge_only = is_bridge_key(a.key);

  plan.replicates = replicates_of(p).value;
  plan.seed = seed_of(p).value;
  plan.keep_histories = p.ensemble.keep_histories;
  plan.indicators.clear();
  for (const std::string& name : p.study.indicators)  // names checked by the declaration
    for (Indicator i : all_indicators)
      if (name == to_string(i)) plan.indicators.push_back(i);
  if (plan.indicators.empty())
    throw InputError("study.indicators", "", "give at least one indicator");
  if (!p.study.band.empty()) plan.band = parse_band("study.band", p.study.band);
  if (!p.study.search_band.empty())
    plan.search_band = parse_band("study.search_band", p.study.search_band);
  plan.sensors.sampling_rate_hz = p.study.sampling_rate;
  plan.sensors.anti_alias_hz = p.study.anti_alias;
  if (p.study.anti_alias > 0 && p.study.sampling_rate > 0 &&
      !(p.study.anti_alias < 0.5 * p.study.sampling_rate))
    throw InputError("study.anti_alias", format_number(p.study.anti_alias),
                     "must lie below the sensors' Nyquist frequency study.sampling_rate / 2 = " +
                         format_number(0.5 * p.study.sampling_rate) + " Hz");
  plan.sensors.noise = read_noise(config, p);
  plan.power.crossings.clear();
  for (double n : p.study.crossings) {
    if (n != std::floor(n) || n > 9e15)
      throw InputError("study.crossings", format_number(n), "must be an integer");
    plan.power.crossings.push_back(static_cast<std::size_t>(n));
  }
  plan.power.target_auc = p.study.target_auc;
  plan.power.false_alarm_rate = p.study.false_alarm_rate;
  plan.power.false_detection = p.study.false_detection;

  // The plan's size, in floating point so that a product that would wrap cannot pass.
  double n_cells = static_cast<double>(plan.n_levels());
  for (const StudyAxis& a : plan.axes) n_cells *= static_cast<double>(a.values.size());
  if (n_cells > 1e5)
    throw InputError("study.axis", format_number(n_cells) + " cells",
                     "at most 1e5 cells (levels x axis values) in one study");
  if (n_cells * static_cast<double>(plan.replicates) > 1e10)
    throw InputError(replicates_of(p).written_as,
                     std::to_string(plan.replicates),
                     "the plan would have " + format_number(n_cells * plan.replicates) +
                         " samples; at most 1e10 in one study");

  // Every cell: the given keys with the axis and condition values set, typed where the key
  // takes a number. Reads a road file once. Without its traffic: a traffic key may get its value
  // from an axis only (study.axis.traffic.headway), and each cell checks its own traffic.
  RunSpec base_parameters = p;
  base_parameters.traffic.count = 0;
  const Scenario base = to_scenario(base_parameters);
  check_planning_fits(p, plan, base, n_cells, max_memory_bytes);
  // A cell's keys are its crossing's: without the study's lists (the levels, their labels, the
  // ensemble.* shorthand's), each of which grows with the plan, so that the cells' keys grow
  // linearly with the cells, not with their square.
  RunSpec crossing_keys = p;
  crossing_keys.study.levels.clear();
  crossing_keys.study.labels.clear();
  crossing_keys.ensemble.damping_ratios.clear();
  crossing_keys.ensemble.speeds.clear();
  crossing_keys.ensemble.vehicles.clear();
  crossing_keys.ensemble.road_classes.clear();
  auto cell_parameters = std::make_shared<std::vector<RunSpec>>();
  cell_parameters->reserve(static_cast<std::size_t>(n_cells));
  in.cells.reserve(static_cast<std::size_t>(n_cells));
  for (std::size_t g = 0; g < plan.n_groups(); ++g) {
    const std::vector<std::size_t> levels = plan.axis_levels(g);
    for (std::size_t l = 0; l < plan.n_levels(); ++l) {
      std::vector<CellValue> values;
      for (std::size_t a = 0; a < plan.axes.size(); ++a)
        values.push_back({"study.axis." + plan.axes[a].key, plan.axes[a].key,
                          plan.axes[a].values[levels[a]],
                          exact_level(exact, plan.axes[a].key, levels[a])});
      values.push_back({p.study.condition.empty() ? "ensemble.damping_ratios" : "study.levels",
                        plan.condition.key, plan.condition.values[l],
                        exact_level(exact, plan.condition.key, l)});
      try {
        RunSpec cp = cell_with(crossing_keys, config, values);
        Scenario s = same_road_keys(cp, p) ? to_scenario(cp, base.road) : to_scenario(cp);
        if (vehicle_of(s) == nullptr)
          throw InputError("vehicle.model", cp.vehicle.model,
                           "a study needs a vehicle preset, not a moving force");
        in.cells.push_back(std::move(s));
        cell_parameters->push_back(std::move(cp));
      } catch (const InputError& e) {
        throw naming_entry(e, values);
      }
    }
  }

  in.cell_parameters = *cell_parameters;
  // Signals: the given ones, or the seed study's.
  plan.signals = signals_of(p).value;
  if (plan.signals.empty()) {
    plan.signals = {"axle1_acc"};
    for (const Scenario& s : in.cells)
      if (axle_distances_behind_front(*vehicle_of(s)).size() >= 2) {
        plan.signals.push_back("axle_difference");
        break;
      }
  }
  // A noise entry names a recorded column of some cell, or a kind that some recorded column is
  // of: noise on a sensor that no cell has would do nothing.
  for (const auto& [name, spec] : plan.sensors.noise) {
    static const std::set<std::string> sensor_kinds{"acc",  "disp", "force",  "rot",   "rot_acc",
                                                    "vel",  "curv", "strain", "moment"};
    const bool is_kind = sensor_kinds.count(name) > 0;
    bool known = false;
    std::set<std::string> kinds;  // of the recorded columns, for the message
    for (std::size_t c = 0; c < std::min<std::size_t>(in.cells.size(), 64) && !known; ++c) {
      for (const Probe& probe : recorded_columns(in.cells[c])) {
        if (sensor_kinds.count(signal_kind(probe.unit))) kinds.insert(signal_kind(probe.unit));
        known = known || probe.name == name || (is_kind && signal_kind(probe.unit) == name);
      }
    }
    const std::string entry =
        std::string(spec.rms > 0 ? "study.noise." : "study.noise_density.") +
        name;
    if (!known && is_kind) {
      std::string recorded;
      for (const std::string& k : kinds) recorded += (recorded.empty() ? "" : ", ") + k;
      throw InputError(entry, "",
                       "no recorded column is of kind '" + name +
                           "', so the noise would do nothing (the recorded kinds: " + recorded +
                           "); add such a sensor or remove the entry");
    }
    if (!known)
      throw InputError(entry, "",
                       "'" + name +
                           "' is neither a recorded column nor a kind (acc, disp, force, "
                           "rot, rot_acc, vel, curv, strain, moment)");
  }

  // Draws: absolute ([study.draw]) or about the cell's value ([study.scatter]), in name order.
  const auto add_draw = [&](const std::string& entry, const std::string& k, Distribution d,
                            bool additive) {
    for (const StudyAxis& a : plan.axes)
      if (a.key == k && !additive)
        throw InputError(entry, "", "'" + k + "' is an axis; draw it or vary it, not both");
    if (k == plan.condition.key && !additive)
      throw InputError(entry, "", "'" + k + "' is the condition; it cannot also be drawn");
    for (const StudyDraw& other : plan.draws)
      if (other.key == k) throw InputError(entry, "", "'" + k + "' is drawn twice");
    // An integer key takes the integer part of each draw.
    const bool integer = parameter_info(k)->allowed.rfind("integer", 0) == 0;
    plan.draws.push_back({k, d, additive, integer, is_bridge_key(k)});
  };
  for (const auto& [entry, text] : config.given()) {
    const bool draw = entry.rfind("study.draw.", 0) == 0;
    const bool scatter = entry.rfind("study.scatter.", 0) == 0;
    if (!draw && !scatter) continue;
    const std::string k =
        varied_key(entry, draw ? "study.draw." : "study.scatter.");
    add_draw(entry, k, parse_distribution(entry, text), scatter);
  }
  if (const auto scatter = speed_scatter_of(p))
    add_draw(scatter->written_as, "vehicle.speed", scatter->value, true);
  std::sort(plan.draws.begin(), plan.draws.end(),
            [](const StudyDraw& a, const StudyDraw& b) { return a.name() < b.name(); });

  check_varied_keys_have_effect(config, p, *cell_parameters, plan);

  if (!plan.draws.empty()) {
    // The nominal value of each draw's key in each cell (a scatter needs a number there), and
    // a check that every key takes a typical drawn value.
    auto nominal = std::make_shared<std::vector<std::vector<double>>>();
    for (const RunSpec& cp : *cell_parameters) {
      std::vector<double> row;
      for (const StudyDraw& d : plan.draws) {
        const std::string entry =
            (d.additive ? "study.scatter." : "study.draw.") + d.key;
        RunSpec trial = cp;
        ParameterList list;
        declare_parameters(list, trial);
        if (!list.takes_number(d.key))
          throw InputError(entry, "",
                           "'" + d.key + "' takes no number (it is " +
                               parameter_info(d.key)->allowed + "); draw a number key");
        const std::optional<double> value = list.number(d.key);
        if (d.additive && !value)
          throw InputError(entry, "",
                           "a scatter needs a number to scatter about; give the key a value, or "
                           "use study.draw");
        const double x = value.value_or(0.0);
        row.push_back(x);
        try {
          const double typical = (d.additive ? x : 0.0) + typical_value(d.distribution);
          list.set_number(d.key, d.integer ? std::floor(typical) : typical);
        } catch (const InputError& e) {
          throw InputError(entry, "", e.what());
        }
      }
      nominal->push_back(std::move(row));
    }
    in.nominal = [nominal](std::size_t cell, std::size_t draw) { return (*nominal)[cell][draw]; };
    const std::vector<StudyDraw> draws = plan.draws;
    const std::vector<Scenario> cells = in.cells;
    in.drawn = [cell_parameters, draws, cells](std::size_t cell,
                                               const std::vector<double>& values) {
      RunSpec cp = (*cell_parameters)[cell];
      {
        ParameterList list;
        declare_parameters(list, cp);
        for (std::size_t k = 0; k < draws.size(); ++k) list.set_number(draws[k].key, values[k]);
      }
      return same_road_keys(cp, (*cell_parameters)[cell]) ? to_scenario(cp, cells[cell].road)
                                                          : to_scenario(cp);
    };
  }
  return in;
}

Study make_study(const StudyInput& input) {
  try {
    Study study(input.plan, input.cells, input.parameters.psd, input.drawn, input.nominal);
    // After the Study's own checks (signals, bands), so that a wrong name is named first.
    check_replicates_differ(input.parameters, input.cells, input.plan);
    return study;
  } catch (const SpecError& e) {
    // The signals may have come from the ensemble.* shorthand: name the key the user wrote.
    if (e.key() == "study.signals")
      throw InputError(signals_of(input.parameters).written_as, e.value(), e.allowed());
    throw with_key(e);
  }
}

}  // namespace vbi
