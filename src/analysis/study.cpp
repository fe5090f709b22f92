#include "vbi/analysis/study.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <unordered_map>

#include "vbi/analysis/approach.hpp"
#include "vbi/analysis/crossing.hpp"
#include "vbi/analysis/road_bank.hpp"
#include "vbi/analysis/sensor_chain.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/random.hpp"
#include "vbi/core/text.hpp"
#include "vbi/recording/crossing_probes.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/signal/peak_frequency.hpp"
#include "vbi/signal/sensor_model.hpp"

namespace vbi {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool same_beam(const BeamSpec& a, const BeamSpec& b) { return a == b; }

/// Equal for cells of the same structure (same_structure): the beam's hash with the damping's.
std::size_t structure_hash(const Scenario& s) {
  std::size_t h = structure_hash(s.beam);
  const double zeta = s.damping.damping_ratio == 0.0 ? 0.0 : s.damping.damping_ratio;  // -0 as +0
  for (const std::size_t v : {std::hash<double>{}(zeta), static_cast<std::size_t>(s.damping.mode_i),
                              static_cast<std::size_t>(s.damping.mode_j)})
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

}  // namespace

bool same_structure(const Scenario& a, const Scenario& b) {
  return same_beam(a.beam, b.beam) && a.damping.damping_ratio == b.damping.damping_ratio &&
         a.damping.mode_i == b.damping.mode_i && a.damping.mode_j == b.damping.mode_j;
}

std::vector<std::size_t> structure_indices(const std::vector<Scenario>& cells) {
  // Each cell is compared only with the first cell of each structure of its hash, not with every
  // cell before it: linear in the cells for any number of distinct structures.
  std::unordered_map<std::size_t, std::vector<std::size_t>> first_cells;  // hash -> first cells
  std::vector<std::size_t> index;
  index.reserve(cells.size());
  std::size_t n_distinct = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<std::size_t>& candidates = first_cells[structure_hash(cells[c])];
    const auto same = std::find_if(candidates.begin(), candidates.end(), [&](std::size_t k) {
      return same_structure(cells[k], cells[c]);
    });
    if (same != candidates.end()) {
      index.push_back(index[*same]);
    } else {
      candidates.push_back(c);
      index.push_back(n_distinct++);
    }
  }
  return index;
}

const char* to_string(SampleStatus status) {
  switch (status) {
    case SampleStatus::pending:
      return "pending";
    case SampleStatus::ok:
      return "ok";
    case SampleStatus::failed:
      return "failed";
  }
  return "pending";
}

struct Study::Workspace {
  Workspace(const PsdSettings& psd, double dt, double x_begin, double x_end)
      : analyzer(psd, dt), roads(x_begin, x_end) {}
  SpectralAnalyzer analyzer;
  RoadBank roads;
  /// The solver (and so the factorisation) of each shared bridge, built on the thread's first
  /// crossing of it and kept: a bridge is factorised once per thread, not once per crossing.
  std::vector<std::unique_ptr<BridgeSolver>> solvers;
};

Study::Study(StudyPlan plan, std::vector<Scenario> cells, const PsdSettings& psd,
             DrawnScenario drawn, NominalValue nominal)
    : plan_(std::move(plan)),
      cells_(std::move(cells)),
      psd_(psd),
      drawn_(std::move(drawn)),
      nominal_(std::move(nominal)) {
  if (plan_.n_samples() == 0)
    throw PreconditionError("Study", "", "the plan is empty (an axis has no level)");
  if (cells_.size() != plan_.n_cells())
    throw PreconditionError(
        "Study", std::to_string(cells_.size()),
        "needs one scenario per cell (" + std::to_string(plan_.n_cells()) + ")");
  if (!plan_.draws.empty() && !(drawn_ && nominal_))
    throw PreconditionError("Study", "", "a plan with draws needs the drawn-scenario functions");
  set_sensor_rate();
  build_bridges();
  build_catalogues();
  check_bands_and_windows();
  set_road_coverage();
  set_approach_classes();
}

void Study::set_sensor_rate() {
  // The sensors' rate: one for the whole study, so that every spectrum is on one grid.
  const double dt0 = cells_.front().solver.dt;
  for (const Scenario& c : cells_) {
    if (c.solver.end_time)
      throw SpecError("solver.end", format_number(*c.solver.end_time),
                      "a study runs every crossing to its exit (solver.end = exit)");
    if (c.solver.dt != dt0 && !(plan_.sensors.sampling_rate_hz > 0))
      throw SpecError("study.sampling_rate", "",
                      "set the sensors' sampling rate when solver.dt differs between cells");
  }
  const double fs = plan_.sensors.sampling_rate_hz > 0 ? plan_.sensors.sampling_rate_hz : 1 / dt0;
  sensor_dt_ = 1.0 / fs;
  frequency_grid_ = SpectralAnalyzer(psd_, sensor_dt_).output_frequencies();
  for (const Scenario& c : cells_) {
    if (fs > 1.0 / c.solver.dt * (1 + 1e-12))
      throw SpecError("study.sampling_rate", format_number(fs),
                      "must not exceed the solver's rate 1/solver.dt = " +
                          format_number(1.0 / c.solver.dt) + " Hz");
    if (plan_.sensors.anti_alias_hz > 0 && !(plan_.sensors.anti_alias_hz < 0.5 / c.solver.dt))
      throw SpecError("study.anti_alias", format_number(plan_.sensors.anti_alias_hz),
                      "must lie below the solver's Nyquist frequency " +
                          format_number(0.5 / c.solver.dt) + " Hz");
  }
}

void Study::build_bridges() {
  // One per distinct structure, built by its first cell.
  cell_bridge_ = structure_indices(cells_);
  for (std::size_t c = 0; c < cells_.size(); ++c)
    if (cell_bridge_[c] == bridges_.size())
      bridges_.emplace_back(cells_[c].beam, cells_[c].damping);
  for (std::size_t g = 0; g < plan_.n_groups(); ++g)
    reference_f1_.push_back(
        bridges_[cell_bridge_[g * plan_.n_levels()]].fundamental_frequency_hz());
}

void Study::build_catalogues() {
  // Each cell's catalogue; every plan signal must exist somewhere.
  signal_units_.assign(plan_.signals.size(), "");
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Scenario& s = cells_[c];
    const VehicleSpec* vehicle = vehicle_of(s);
    if (vehicle == nullptr)
      throw PreconditionError("Study", "moving_force", "a study needs a vehicle in every cell");
    validate(*vehicle);
    catalogues_.emplace_back(
        vehicle_crossing_probes(bridges_[cell_bridge_[c]].beam(), vehicle_specs(s), s.sensors),
        vehicle);
    std::vector<bool> applies;
    for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
      const SignalDefinition* d = catalogues_.back().find(plan_.signals[j]);
      applies.push_back(d != nullptr);
      if (d) signal_units_[j] = d->unit;
    }
    applies_.push_back(applies);
  }
  for (std::size_t j = 0; j < plan_.signals.size(); ++j)
    if (signal_units_[j].empty()) {
      std::vector<std::string> names;
      for (const SignalDefinition& d : catalogues_.front().signals()) names.push_back(d.name);
      throw SpecError("study.signals", plan_.signals[j],
                      "is a signal of none of the study's cells" +
                          did_you_mean(plan_.signals[j], names) +
                          " The first cell's signals: " + join(names, ", "));
    }
}

void Study::check_bands_and_windows() const {
  const SpectralAnalyzer analyzer(psd_, sensor_dt_);
  for (std::size_t g = 0; g < plan_.n_groups(); ++g) {
    analyzer.check_band_resolved(band(g));
    analyzer.check_band_resolved(search_band(g));
  }
  // Every signal's window must fit the DFT in every cell (a speed drawn lower can still make one
  // sample's window too long: that sample fails, naming psd.n_fft).
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Scenario& s = cells_[c];
    const CrossingGeometry g = crossing_geometry(s);
    for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
      if (!applies_[c][j]) continue;
      const auto [t0, t1] = window_times(g, catalogues_[c].find(plan_.signals[j])->window);
      const double n = std::floor((t1 - t0) / sensor_dt_ + 1e-9) + 1;
      if (n > static_cast<double>(psd_.n_fft))
        throw SpecError("psd.n_fft", std::to_string(psd_.n_fft),
                        "must be at least the longest signal window (" + plan_.signals[j] +
                            " in cell " + std::to_string(c) + " at " +
                            format_number(s.motion.speed) + " m/s: " + format_number(n) +
                            " samples)");
    }
  }
}

void Study::set_road_coverage() {
  // One road coverage for every cell: the same seed gives the same road whatever the vehicle,
  // speed or bridge, so the condition levels of a group meet the same road.
  double longest = 0.0, earliest = 0.0, beam_length = 0.0, dx = 0.01;
  for (const Scenario& s : cells_) {
    longest = std::max(longest, axle_distances_behind_front(*vehicle_of(s)).back());
    earliest = std::min(earliest, s.motion.start);
    beam_length = std::max(beam_length, s.beam.total_length());
    if (const auto* iso = std::get_if<Iso8608RoadSource>(&s.road.source)) dx = iso->iso.dx;
  }
  double footprint = 0.0;
  for (const Scenario& c : cells_) footprint = std::max(footprint, c.road.footprint);
  const double pad = 0.5 * footprint + 2 * dx;
  path_begin_ = earliest - longest - pad;
  // Resampled sensors need the crossing to run on past the exit (run_sample).
  double fastest = 0.0;
  for (const Scenario& c : cells_) fastest = std::max(fastest, c.motion.speed);
  tail_time_ =
      plan_.sensors.resamples()
          ? 2.0 * sensor_dt_ +
                (plan_.sensors.anti_alias_hz > 0 ? 10.0 / plan_.sensors.anti_alias_hz : 0.0)
          : 0.0;
  path_end_ = beam_length + longest + pad + 1.0 +  // the front axle when the rear exits
              1.5 * fastest * tail_time_;
  // Traffic: every vehicle's path at the cell's values, with half its length again on either
  // side for draws (a drawn headway or speed moves the vehicles; a sample beyond fails, saying
  // so). Cells of one vehicle keep the coverage above, and so their roads.
  for (const Scenario& c : cells_) {
    if (c.traffic.empty()) continue;
    double end = crossing_end_time(c);
    if (tail_time_ > 0) end += tail_time_;
    const auto [first, last] = wheel_path(c, end);
    const double margin = 0.5 * (last - first) + pad + 1.0;
    path_begin_ = std::min(path_begin_, first - margin);
    path_end_ = std::max(path_end_, last + margin);
  }
}

void Study::set_approach_classes() {
  // Cells whose keys differ only in the bridge's, over bridges of one length, drive the same
  // vehicles at the same speeds over the same roads: one class, told by the levels of the other
  // axes and of the condition unless it is the bridge's. A draw of another key gives every sample
  // vehicles or motions of its own: then nothing is shared.
  shares_approaches_ = std::all_of(plan_.draws.begin(), plan_.draws.end(),
                                   [](const StudyDraw& d) { return d.bridge_only; });
  std::map<std::pair<std::vector<std::size_t>, double>, std::size_t> classes;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const SampleCoordinates first = plan_.sample(c * plan_.replicates);
    std::vector<std::size_t> levels;
    for (std::size_t a = 0; a < plan_.axes.size(); ++a)
      if (!plan_.axes[a].bridge_only) levels.push_back(first.axis_levels[a]);
    levels.push_back(plan_.condition.bridge_only ? 0 : first.level);
    const auto found =
        classes.emplace(std::make_pair(levels, cells_[c].beam.total_length()), classes.size());
    cell_approach_.push_back(found.first->second);
  }
}

Study::~Study() = default;

void Study::WorkspaceDeleter::operator()(Workspace* w) const { delete w; }

Study::WorkspacePtr Study::make_workspace() const {
  return WorkspacePtr(new Workspace(psd_, sensor_dt_, path_begin_, path_end_));
}

FrequencyBand Study::band(std::size_t group) const {
  return plan_.band ? *plan_.band : band_around(reference_f1_[group], psd_);
}

FrequencyBand Study::search_band(std::size_t group) const {
  return plan_.search_band ? *plan_.search_band
                           : FrequencyBand{0.5 * reference_f1_[group], 1.5 * reference_f1_[group]};
}

SampleResult Study::run_sample(std::size_t index, HistoryTable* history) const {
  return run_sample(index, *make_workspace(), history);
}

Scenario Study::sample_scenario(const SampleCoordinates& c, std::vector<double>& draws) const {
  draws.clear();
  if (plan_.draws.empty()) return cells_[c.cell];
  for (std::size_t k = 0; k < plan_.draws.size(); ++k) {
    const StudyDraw& d = plan_.draws[k];
    std::mt19937_64 engine(stream_seed(plan_.seed, c.index, d.name()));
    const double x = d.distribution.draw(engine);
    const double value = d.additive ? nominal_(c.cell, k) + x : x;
    // An integer key (traffic.count) takes the drawn number's integer part: uniform(0, 2) is 0 or
    // 1 with equal probability.
    draws.push_back(d.integer ? std::floor(value) : value);
  }
  return drawn_(c.cell, draws);
}

Study::SampleRoad Study::sample_road(const Scenario& s, std::size_t replicate,
                                     Workspace& workspace) const {
  SampleRoad road;
  if (const auto* iso = std::get_if<Iso8608RoadSource>(&s.road.source)) {
    // The replicate's realisation of the cell's source, shared by its levels and cells.
    road.profile = &workspace.roads.road(iso->iso, iso->iso.seed + replicate, s.road.footprint,
                                         s.road.features);
  } else {
    road.own = make_road_profile(s.road, path_begin_, path_end_);
    road.profile = road.own.get();
  }
  return road;
}

void Study::check_coverage(const Scenario& s) const {
  const auto [path_first, path_last] = wheel_path(s, crossing_end_time(s));
  if (path_first < path_begin_ || path_last > path_end_)
    throw NumericalError("the drawn vehicle travels beyond the study's road coverage [" +
                         format_number(path_begin_) + ", " + format_number(path_end_) + "] m" +
                         (s.traffic.empty()
                              ? std::string()
                              : std::string(" (drawn traffic: give the cells the most "
                                            "vehicles drawn, traffic.count, so that the road "
                                            "covers them)")));
}

Study::SampleBridge Study::sample_bridge(const Scenario& s, std::size_t cell,
                                         Workspace& workspace) const {
  SampleBridge out;
  const std::size_t b = cell_bridge_[cell];
  if (!same_structure(s, cells_[cell])) {  // the draws changed the structure: a bridge of its own
    out.own = std::make_unique<Bridge>(s.beam, s.damping);
    out.bridge = out.own.get();
    return out;
  }
  if (workspace.solvers.size() < bridges_.size()) workspace.solvers.resize(bridges_.size());
  if (!workspace.solvers[b]) workspace.solvers[b] = make_bridge_solver(bridges_[b]);
  out.bridge = &bridges_[b];
  out.shared_solver = workspace.solvers[b].get();
  return out;
}

std::vector<std::string> Study::measured_columns(std::size_t cell) const {
  // In name order: the noise streams are named by column, so the order of the signals does not
  // matter.
  std::vector<std::string> measured;
  for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
    if (!applies_[cell][j]) continue;
    const auto& sources = catalogues_[cell].find(plan_.signals[j])->sources;
    measured.insert(measured.end(), sources.begin(), sources.end());
  }
  std::sort(measured.begin(), measured.end());
  measured.erase(std::unique(measured.begin(), measured.end()), measured.end());
  return measured;
}

void Study::add_indicators(const HistoryTable& record, const Scenario& s,
                           const SampleCoordinates& c, Workspace& workspace,
                           SampleResult& result) const {
  const std::size_t n_indicators = plan_.indicators.size();
  const CrossingGeometry geometry = crossing_geometry(s);
  const std::size_t n_bins = frequency_grid_.size();
  for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
    if (!applies_[c.cell][j]) continue;
    const std::vector<double> x =
        extract_signal(record, geometry, *catalogues_[c.cell].find(plan_.signals[j]), sensor_dt_);
    const Spectrum& spectrum = workspace.analyzer.periodogram(x);
    const IndicatorInput input{x, spectrum, band(c.group), search_band(c.group)};
    for (std::size_t k = 0; k < n_indicators; ++k) {
      const IndicatorDefinition& indicator = indicator_definition(plan_.indicators[k]);
      const double value = indicator.value(input);
      // An indicator that identifies nothing (no peak in the search band) is NaN and the sample
      // stays ok (the summary counts the values it has, n_ok); any other NaN is a failure.
      if (!std::isfinite(value) && !indicator.may_be_unidentified)
        throw NumericalError(std::string("the ") + indicator.name + " of " + plan_.signals[j] +
                             " is not finite");
      result.indicators[j * n_indicators + k] = value;
    }
    result.psd[j].assign(
        spectrum.density.begin(),
        spectrum.density.begin() + static_cast<long>(std::min(n_bins, spectrum.density.size())));
  }
}

Study::PreparedSample Study::prepare_sample(const SampleCoordinates& c, Workspace& workspace,
                                            SampleResult& result) const {
  PreparedSample p;
  Scenario& s = p.scenario;
  s = sample_scenario(c, result.draws);
  if (!(s.motion.speed > 0.0))
    throw NumericalError("the drawn speed " + format_number(s.motion.speed) + " m/s is not > 0");
  result.driven_speed = s.motion.speed;
  p.road = sample_road(s, c.replicate, workspace);
  // Resampled records end at the last sensor sample at or before the last solver step: run two
  // sensor steps past the exit so that every window (the axle difference's rear record reaches
  // the exit itself) lies inside the sensor's record, and the filter's end transient outside.
  if (tail_time_ > 0) s.solver.end_time = crossing_end_time(s) + tail_time_;
  check_coverage(s);
  // Every window starts when the front axle reaches the bridge: the approach rows are not kept
  // (unless histories are), less the anti-alias filter's settling time.
  const double lead =
      std::max(1.0 / s.motion.speed,
               plan_.sensors.anti_alias_hz > 0 ? 10.0 / plan_.sensors.anti_alias_hz : 0.0);
  p.record_from = plan_.keep_histories ? 0.0 : std::max(0.0, first_entry_time(s) - lead);
  return p;
}

struct Study::SharedApproach {
  Approach approach;
  double bridge_length;  ///< [m] the drawn bridge's, when bridge keys are drawn
};

SampleResult Study::run_sample(std::size_t index, Workspace& workspace,
                               HistoryTable* history) const {
  return run_sample_with(index, workspace, history, nullptr);
}

SampleResult Study::run_sample_with(std::size_t index, Workspace& workspace, HistoryTable* history,
                                    const SharedApproach* shared) const {
  const SampleCoordinates c = sample(index);
  SampleResult result;
  result.index = index;
  result.indicators.assign(plan_.signals.size() * plan_.indicators.size(), nan);
  result.psd.assign(plan_.signals.size(), {});
  result.driven_speed = nan;  // until the scenario is drawn
  try {
    PreparedSample p = prepare_sample(c, workspace, result);
    Scenario& s = p.scenario;
    const SampleBridge bridge = sample_bridge(s, c.cell, workspace);
    // Unless the history is kept, the crossing records only the columns the signals are formed
    // from.
    const std::vector<std::string> measured = measured_columns(c.cell);
    if (history == nullptr) s.sensors.recorded = measured;
    // A drawn bridge of another length meets its vehicles at another time: its own approach.
    const Approach* approach = shared != nullptr && shared->bridge_length == s.beam.total_length()
                                   ? &shared->approach
                                   : nullptr;
    CrossingResult crossing = simulate_crossing(*bridge.bridge, s, *p.road.profile, p.record_from,
                                                bridge.shared_solver, approach);
    HistoryTable record = sensed_record(std::move(crossing.history), measured, catalogues_[c.cell],
                                        plan_.sensors, s.solver.dt, sensor_dt_, plan_.seed, index);
    add_indicators(record, s, c, workspace, result);
    result.status = SampleStatus::ok;
    if (history) *history = std::move(record);
  } catch (const std::exception& e) {
    result.status = SampleStatus::failed;
    result.message = e.what();
  }
  return result;
}

std::vector<std::vector<std::size_t>> Study::approach_groups(
    const std::vector<std::size_t>& indices) const {
  std::vector<std::vector<std::size_t>> groups;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> group_of;  // (replicate, class)
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (!shares_approaches_) {
      groups.push_back({k});
      continue;
    }
    const SampleCoordinates c = sample(indices[k]);
    const auto found =
        group_of.emplace(std::make_pair(c.replicate, cell_approach_[c.cell]), groups.size());
    if (found.second) groups.emplace_back();
    groups[found.first->second].push_back(k);
  }
  return groups;
}

std::unique_ptr<Study::SharedApproach> Study::shared_approach(std::size_t index,
                                                              Workspace& workspace) const {
  try {
    SampleResult scratch;
    const PreparedSample p = prepare_sample(sample(index), workspace, scratch);
    return std::make_unique<SharedApproach>(
        SharedApproach{drive_approach(p.scenario, *p.road.profile, p.record_from),
                       p.scenario.beam.total_length()});
  } catch (const std::exception&) {
    // Each sample drives its own approach and fails at its own point, with its own message.
    return nullptr;
  }
}

void Study::run_group(const std::vector<std::size_t>& group,
                      const std::vector<std::size_t>& indices, Workspace& workspace,
                      std::vector<SampleResult>& results) const {
  const std::unique_ptr<SharedApproach> approach =
      group.size() > 1 ? shared_approach(indices[group.front()], workspace) : nullptr;
  for (const std::size_t k : group) {
    const std::size_t index = indices[k];
    SampleResult& result = results[k];
    if (plan_.keep_histories) {
      auto history = std::make_shared<HistoryTable>(std::vector<std::string>{}, 0);
      result = run_sample_with(index, workspace, history.get(), approach.get());
      if (result.status == SampleStatus::ok) result.history = std::move(history);
    } else {
      result = run_sample_with(index, workspace, nullptr, approach.get());
    }
  }
}

std::size_t Study::chunk_size(int n_threads) {
  // Chunks of 32 samples per thread (~0.1 s of work): the journal is written between chunks,
  // outside the parallel loop, so an interruption loses at most one chunk of work.
  return static_cast<std::size_t>(n_threads > 0 ? n_threads : omp_get_max_threads()) * 32;
}

std::vector<std::size_t> Study::road_order(std::vector<std::size_t> indices) const {
  std::stable_sort(indices.begin(), indices.end(), [&](std::size_t a, std::size_t b) {
    const std::size_t ra = plan_.sample(a).replicate, rb = plan_.sample(b).replicate;
    return ra != rb ? ra < rb : a < b;
  });
  return indices;
}

void Study::run(const std::vector<std::size_t>& given, int n_threads,
                const std::function<void(std::vector<SampleResult>&)>& on_chunk,
                const std::atomic<bool>& stop) const {
  const std::vector<std::size_t> indices = road_order(given);
  const std::size_t chunk = chunk_size(n_threads);
  std::size_t begin = 0;
  run(
      [&] {
        const std::size_t end = std::min(indices.size(), begin + chunk);
        std::vector<std::size_t> next(indices.begin() + static_cast<long>(begin),
                                      indices.begin() + static_cast<long>(end));
        begin = end;
        return next;
      },
      n_threads, on_chunk, stop);
}

void Study::run(const NextIndices& next, int n_threads,
                const std::function<void(std::vector<SampleResult>&)>& on_chunk,
                const std::atomic<bool>& stop) const {
  const int threads = n_threads > 0 ? n_threads : omp_get_max_threads();
  std::vector<WorkspacePtr> workspaces;
  for (int t = 0; t < threads; ++t) workspaces.push_back(make_workspace());
  while (!stop.load()) {
    const std::vector<std::size_t> indices = next();
    if (indices.empty()) break;
    std::vector<SampleResult> results(indices.size());
    // The groups of samples that share an approach, in contiguous blocks, one a thread: the
    // samples of one replicate (adjacent in road order) then run on one thread, which generates
    // their road once (Workspace::roads) and drives each approach once; a block of the same
    // plan's samples costs about the same as the others.
    const std::vector<std::vector<std::size_t>> groups = approach_groups(indices);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long g = 0; g < static_cast<long>(groups.size()); ++g)
      run_group(groups[static_cast<std::size_t>(g)], indices,
                *workspaces[static_cast<std::size_t>(omp_get_thread_num())], results);
    on_chunk(results);
  }
}

}  // namespace vbi
