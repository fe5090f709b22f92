#include "vbi/analysis/study.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/random.hpp"
#include "vbi/coupling/approach_memo.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/signal/peak_frequency.hpp"
#include "vbi/signal/sensor_model.hpp"

namespace vbi {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool same_beam(const BeamSpec& a, const BeamSpec& b) { return a == b; }

/// Two ISO 8608 sources that generate the same profile for the same seed.
bool same_generator(const Iso8608Spec& a, const Iso8608Spec& b) {
  return a.psd_level == b.psd_level && a.waviness == b.waviness && a.n_min == b.n_min &&
         a.n_max == b.n_max && a.dx == b.dx;
}

}  // namespace

bool same_structure(const Scenario& a, const Scenario& b) {
  return same_beam(a.beam, b.beam) && a.damping.damping_ratio == b.damping.damping_ratio &&
         a.damping.mode_i == b.damping.mode_i && a.damping.mode_j == b.damping.mode_j;
}

std::vector<std::size_t> structure_indices(const std::vector<Scenario>& cells) {
  std::vector<std::size_t> index;
  std::size_t n_distinct = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::size_t k = 0;
    while (k < c && !same_structure(cells[k], cells[c])) ++k;
    index.push_back(k < c ? index[k] : n_distinct++);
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
  Workspace(const PsdSettings& psd, double dt) : analyzer(psd, dt) {}
  /// Generators of the ISO 8608 sources met so far (a few: one per road class of the plan).
  std::vector<std::pair<Iso8608Spec, std::unique_ptr<Iso8608Generator>>> generators;
  SpectralAnalyzer analyzer;
  /// The last few road realisations generated (an ISO 8608 road is shared by every condition
  /// level and axis cell of its replicate; Study::run orders the samples so that those run close
  /// together): generating one costs an inverse FFT of the whole coverage.
  struct CachedRoad {
    const Iso8608Generator* generator;
    unsigned long seed;
    double footprint;
    std::unique_ptr<const SampledProfile> profile;
    /// The approaches driven over it: the condition levels of a replicate share theirs.
    std::unique_ptr<ApproachMemo> approaches;
  };
  static constexpr std::size_t road_cache_size = 16;
  std::vector<CachedRoad> roads;  ///< oldest first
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
  // The sensors' rate: one for the whole study, so that every spectrum is on one grid.
  const double dt0 = cells_.front().solver.dt;
  for (const Scenario& c : cells_) {
    if (c.solver.end_time)
      throw SpecError(ParameterId::solver_end, format_number(*c.solver.end_time),
                      "a study runs every crossing to its exit (solver.end = exit)");
    if (c.solver.dt != dt0 && !(plan_.sensors.sampling_rate_hz > 0))
      throw SpecError(ParameterId::study_sampling_rate, "",
                      "set the sensors' sampling rate when solver.dt differs between cells");
  }
  const double fs = plan_.sensors.sampling_rate_hz > 0 ? plan_.sensors.sampling_rate_hz : 1 / dt0;
  sensor_dt_ = 1.0 / fs;
  for (const Scenario& c : cells_) {
    if (fs > 1.0 / c.solver.dt * (1 + 1e-12))
      throw SpecError(ParameterId::study_sampling_rate, format_number(fs),
                      "must not exceed the solver's rate 1/solver.dt = " +
                          format_number(1.0 / c.solver.dt) + " Hz");
    if (plan_.sensors.anti_alias_hz > 0 && !(plan_.sensors.anti_alias_hz < 0.5 / c.solver.dt))
      throw SpecError(ParameterId::study_anti_alias, format_number(plan_.sensors.anti_alias_hz),
                      "must lie below the solver's Nyquist frequency " +
                          format_number(0.5 / c.solver.dt) + " Hz");
  }

  // Bridges: one per distinct structure, built by its first cell.
  cell_bridge_ = structure_indices(cells_);
  for (std::size_t c = 0; c < cells_.size(); ++c)
    if (cell_bridge_[c] == bridges_.size())
      bridges_.emplace_back(cells_[c].beam, cells_[c].damping);
  for (std::size_t g = 0; g < plan_.n_groups(); ++g)
    reference_f1_.push_back(
        bridges_[cell_bridge_[g * plan_.n_levels()]].fundamental_frequency_hz());

  // Signals: each cell's catalogue; every plan signal must exist somewhere.
  signal_units_.assign(plan_.signals.size(), "");
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Scenario& s = cells_[c];
    const VehicleSpec* vehicle = vehicle_of(s);
    if (vehicle == nullptr)
      throw PreconditionError("Study", "moving_force", "a study needs a vehicle in every cell");
    validate(*vehicle);
    catalogues_.emplace_back(VehicleBridgeSystem::make_probes(bridges_[cell_bridge_[c]].beam(),
                                                              vehicle_specs(s), s.sensors),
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
    if (signal_units_[j].empty())
      throw SpecError(ParameterId::study_signals, plan_.signals[j],
                      "is a signal of none of the study's cells");

  const SpectralAnalyzer analyzer(psd_, sensor_dt_);
  frequency_grid_ = analyzer.output_frequencies();
  for (std::size_t g = 0; g < plan_.n_groups(); ++g) {
    analyzer.check_band_resolved(band(g));
    analyzer.check_band_resolved(search_band(g));
  }
  // Every signal's window must fit the DFT in every cell (a speed drawn lower can still make one
  // sample's window too long: that sample fails, naming psd.n_fft).
  double longest = 0.0, earliest = 0.0, beam_length = 0.0, dx = 0.01;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Scenario& s = cells_[c];
    const VehicleSpec& v = *vehicle_of(s);
    longest = std::max(longest, axle_distances_behind_front(v).back());
    earliest = std::min(earliest, s.motion.start);
    beam_length = std::max(beam_length, s.beam.total_length());
    if (const auto* iso = std::get_if<Iso8608RoadSource>(&s.road.source)) dx = iso->iso.dx;
    const CrossingGeometry g = crossing_geometry(s);
    for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
      if (!applies_[c][j]) continue;
      const auto [t0, t1] = window_times(g, catalogues_[c].find(plan_.signals[j])->window);
      const double n = std::floor((t1 - t0) / sensor_dt_ + 1e-9) + 1;
      if (n > static_cast<double>(psd_.n_fft))
        throw SpecError(ParameterId::psd_n_fft, std::to_string(psd_.n_fft),
                        "must be at least the longest signal window (" + plan_.signals[j] +
                            " in cell " + std::to_string(c) + " at " +
                            format_number(s.motion.speed) + " m/s: " + format_number(n) +
                            " samples)");
    }
  }
  // One road coverage for every cell: the same seed gives the same road whatever the vehicle,
  // speed or bridge, so the condition levels of a group meet the same road.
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

Study::~Study() = default;

void Study::WorkspaceDeleter::operator()(Workspace* w) const { delete w; }

Study::WorkspacePtr Study::make_workspace() const {
  return WorkspacePtr(new Workspace(psd_, sensor_dt_));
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

SampleResult Study::run_sample(std::size_t index, Workspace& workspace,
                               HistoryTable* history) const {
  const SampleCoordinates c = sample(index);
  SampleResult result;
  result.index = index;
  const std::size_t n_signals = plan_.signals.size();
  const std::size_t n_indicators = plan_.indicators.size();
  result.indicators.assign(n_signals * n_indicators, nan);
  result.psd.assign(n_signals, {});
  result.driven_speed = nan;  // until the scenario is drawn
  try {
    Scenario s = sample_scenario(c, result.draws);
    if (!(s.motion.speed > 0.0))
      throw NumericalError("the drawn speed " + format_number(s.motion.speed) + " m/s is not > 0");
    result.driven_speed = s.motion.speed;
    const Scenario& cell = cells_[c.cell];

    // The road: the replicate's realisation of the cell's source, over the study's coverage.
    std::unique_ptr<RoadProfile> road;  // a road of this sample alone (not ISO 8608)
    const RoadProfile* road_used = nullptr;
    ApproachMemo* approaches = nullptr;  // the approaches over road_used, if it is cached
    if (const auto* iso = std::get_if<Iso8608RoadSource>(&s.road.source)) {
      Iso8608Generator* generator = nullptr;
      for (auto& [spec, g] : workspace.generators)
        if (same_generator(spec, iso->iso)) generator = g.get();
      if (generator == nullptr) {
        Iso8608Spec range = iso->iso;
        range.x_begin = path_begin_;
        range.x_end = path_end_;
        workspace.generators.emplace_back(range, std::make_unique<Iso8608Generator>(range));
        generator = workspace.generators.back().second.get();
      }
      const unsigned long seed = iso->iso.seed + c.replicate;
      auto& cache = workspace.roads;
      const auto hit =
          std::find_if(cache.begin(), cache.end(), [&](const Workspace::CachedRoad& r) {
            return r.generator == generator && r.seed == seed && r.footprint == s.road.footprint;
          });
      if (hit != cache.end()) {
        road_used = hit->profile.get();
        approaches = hit->approaches.get();
      } else {
        SampledProfile profile = generator->generate(seed);
        auto made =
            s.road.footprint > 0
                ? std::make_unique<const SampledProfile>(moving_average(profile, s.road.footprint))
                : std::make_unique<const SampledProfile>(std::move(profile));
        if (cache.size() == Workspace::road_cache_size) cache.erase(cache.begin());
        auto memo = std::make_unique<ApproachMemo>(*made);
        cache.push_back({generator, seed, s.road.footprint, std::move(made), std::move(memo)});
        road_used = cache.back().profile.get();
        approaches = cache.back().approaches.get();
      }
    } else {
      road = make_road_profile(s.road, path_begin_, path_end_);
      road_used = road.get();
    }
    // Resampled records end at the last sensor sample at or before the last solver step: run two
    // sensor steps past the exit so that every window (the axle difference's rear record reaches
    // the exit itself) lies inside the sensor's record, and the filter's end transient outside.
    if (tail_time_ > 0) s.solver.end_time = crossing_end_time(s) + tail_time_;
    const auto [path_first, path_last] = wheel_path(s, crossing_end_time(s));
    if (path_first < path_begin_ || path_last > path_end_)
      throw NumericalError("the drawn vehicle travels beyond the study's road coverage [" +
                           format_number(path_begin_) + ", " + format_number(path_end_) + "] m" +
                           (s.traffic.empty()
                                ? std::string()
                                : std::string(" (drawn traffic: give the cells the most "
                                              "vehicles drawn, traffic.count, so that the road "
                                              "covers them)")));

    // Every window starts when the front axle reaches the bridge: the approach rows are not kept
    // (unless histories are), less the anti-alias filter's settling time.
    const double lead =
        std::max(1.0 / s.motion.speed,
                 plan_.sensors.anti_alias_hz > 0 ? 10.0 / plan_.sensors.anti_alias_hz : 0.0);
    const double record_from =
        plan_.keep_histories ? 0.0 : std::max(0.0, first_entry_time(s) - lead);
    std::unique_ptr<Bridge> own_bridge;
    const std::size_t b = cell_bridge_[c.cell];
    const Bridge* bridge = &bridges_[b];
    BridgeSolver* shared_solver = nullptr;
    if (!same_structure(s, cell)) {  // the draws changed the structure: a bridge of its own
      own_bridge = std::make_unique<Bridge>(s.beam, s.damping);
      bridge = own_bridge.get();
    } else {
      if (workspace.solvers.size() < bridges_.size()) workspace.solvers.resize(bridges_.size());
      if (!workspace.solvers[b]) workspace.solvers[b] = make_bridge_solver(*bridge);
      shared_solver = workspace.solvers[b].get();
    }
    // The recorded columns the signals are formed from, in name order (the noise streams are
    // named by column, so the order of the signals does not matter). Unless the history is
    // kept, the crossing records only these.
    const SignalCatalogue& catalogue = catalogues_[c.cell];
    std::vector<std::string> measured;
    for (std::size_t j = 0; j < n_signals; ++j) {
      if (!applies_[c.cell][j]) continue;
      const auto& sources = catalogue.find(plan_.signals[j])->sources;
      measured.insert(measured.end(), sources.begin(), sources.end());
    }
    std::sort(measured.begin(), measured.end());
    measured.erase(std::unique(measured.begin(), measured.end()), measured.end());
    if (history == nullptr) s.sensors.recorded = measured;

    CrossingResult crossing =
        simulate_crossing(*bridge, s, *road_used, record_from, shared_solver, approaches);
    HistoryTable& h = crossing.history;

    // The sensors (signal/sensor_model): each recorded column anti-alias filtered, resampled to
    // the sensor rate and given its noise, from a stream named by the column.
    const SensorSettings& sensors = plan_.sensors;
    std::vector<std::vector<double>> columns;
    for (const std::string& name : measured) {
      const SensorSpec sensor = sensors.sensor_for(name, catalogue.find(name)->unit);
      const bool noisy = sensor.noise_rms > 0 || sensor.noise_density > 0;
      if (!sensors.resamples() && !noisy) {  // the column as recorded: nothing to do
        columns.emplace_back();
        continue;
      }
      NormalSource normal(stream_seed(plan_.seed, index, "noise:" + name));
      columns.push_back(apply_sensor(sensor, h.column(name), s.solver.dt, normal));
    }
    HistoryTable sensed({}, 0);
    if (sensors.resamples()) {  // a record of its own, on the sensor's time grid
      std::vector<std::string> names{"t"};
      names.insert(names.end(), measured.begin(), measured.end());
      const std::size_t n_rows = columns.empty() ? 0 : columns.front().size();
      sensed = HistoryTable(names, n_rows);
      const double t0 = h.n_rows() > 0 ? h(0, h.column_index("t")) : 0.0;
      for (std::size_t i = 0; i < n_rows; ++i) {
        double* row = sensed.append_row();
        row[0] = t0 + static_cast<double>(i) * sensor_dt_;
        for (std::size_t k = 0; k < columns.size(); ++k) row[1 + k] = columns[k][i];
      }
    } else {  // the solver's grid: the noisy columns go back in place
      for (std::size_t k = 0; k < measured.size(); ++k) {
        if (columns[k].empty()) continue;
        const std::size_t col = h.column_index(measured[k]);
        for (std::size_t i = 0; i < h.n_rows(); ++i) h(i, col) = columns[k][i];
      }
    }
    HistoryTable& record = sensors.resamples() ? sensed : h;

    const CrossingGeometry geometry = crossing_geometry(s);
    const std::size_t n_bins = frequency_grid_.size();
    const FrequencyBand power_band = band(c.group), peak_band = search_band(c.group);
    for (std::size_t j = 0; j < n_signals; ++j) {
      if (!applies_[c.cell][j]) continue;
      const std::vector<double> x =
          extract_signal(record, geometry, *catalogue.find(plan_.signals[j]), sensor_dt_);
      const Spectrum& spectrum = workspace.analyzer.periodogram(x);
      for (std::size_t k = 0; k < n_indicators; ++k) {
        double value = nan;
        switch (plan_.indicators[k]) {
          case Indicator::band_power:
            value = SpectralAnalyzer::band_power(spectrum, power_band);
            break;
          case Indicator::rms: {
            double ss = 0;
            for (double v : x) ss += v * v;
            value = std::sqrt(ss / static_cast<double>(x.size()));
            break;
          }
          case Indicator::peak_frequency:
            if (const auto peak = find_interior_peak(spectrum, peak_band.low_hz, peak_band.high_hz))
              value = peak->frequency_hz;
            break;
        }
        // A spectrum without a peak in the search band identifies nothing: NaN, the sample stays
        // ok (the summary counts the values it has, n_ok).
        const bool unidentified = plan_.indicators[k] == Indicator::peak_frequency;
        if (!std::isfinite(value) && !unidentified)
          throw NumericalError(std::string("the ") + to_string(plan_.indicators[k]) + " of " +
                               plan_.signals[j] + " is not finite");
        result.indicators[j * n_indicators + k] = value;
      }
      result.psd[j].assign(
          spectrum.density.begin(),
          spectrum.density.begin() + static_cast<long>(std::min(n_bins, spectrum.density.size())));
    }
    result.status = SampleStatus::ok;
    if (history) *history = std::move(record);
  } catch (const std::exception& e) {
    result.status = SampleStatus::failed;
    result.message = e.what();
  }
  return result;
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
    // Contiguous blocks, one a thread: the samples of one replicate (its condition levels and
    // cells, adjacent in road order) then run on one thread, which generates their road once and
    // replays their shared approach (Workspace::roads); a block of the same plan's samples costs
    // about the same as the others.
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long k = 0; k < static_cast<long>(indices.size()); ++k) {
      Workspace& w = *workspaces[static_cast<std::size_t>(omp_get_thread_num())];
      const std::size_t index = indices[static_cast<std::size_t>(k)];
      SampleResult& result = results[static_cast<std::size_t>(k)];
      if (plan_.keep_histories) {
        auto history = std::make_shared<HistoryTable>(std::vector<std::string>{}, 0);
        result = run_sample(index, w, history.get());
        if (result.status == SampleStatus::ok) result.history = std::move(history);
      } else {
        result = run_sample(index, w);
      }
    }
    on_chunk(results);
  }
}

}  // namespace vbi
