#include "vbi/analysis/ensemble.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/road/iso8608.hpp"

namespace vbi {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// SplitMix64 (Steele, Lea & Flood 2014): decorrelates (seed, index) into a generator seed.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Standard normal draws by Box–Muller on the raw 64-bit output, so that the numbers are the same
/// with any standard library (std::normal_distribution is implementation-defined).
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    have_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace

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

struct Ensemble::Workspace {
  Workspace(const PsdSettings& psd, double dt) : analyzer(psd, dt) {}
  std::map<std::size_t, std::unique_ptr<Iso8608Generator>> generators;  ///< by plan road index
  SpectralAnalyzer analyzer;
};

SampleSpec EnsemblePlan::sample(std::size_t i) const {
  SampleSpec s;
  s.index = i;
  s.profile = i % n_profiles;
  i /= n_profiles;
  s.damping = i % damping_ratios.size();
  i /= damping_ratios.size();
  s.speed = i % speeds.size();
  i /= speeds.size();
  s.road = i % roads.size();
  s.vehicle = i / roads.size();
  s.road_seed = base_road_seed + s.profile;
  return s;
}

Ensemble::Ensemble(const Scenario& base, const PsdSettings& psd, EnsemblePlan plan)
    : plan_(std::move(plan)), base_(base), psd_(psd) {
  if (plan_.n_samples() == 0)
    throw PreconditionError("Ensemble", "", "the plan is empty (an axis has no level)");
  if (base_.solver.end_time)
    throw SpecError(ParameterId::solver_end, format_number(*base_.solver.end_time),
                    "an ensemble runs every crossing to its exit (solver.end = exit)");
  const Bridge reference(base_.beam, base_.damping);
  double longest = 0.0;
  for (const EnsembleVehicle& v : plan_.vehicles) {
    validate(v.spec);
    longest = std::max(longest, v.spec.axles.front().offset - v.spec.axles.back().offset);
    catalogues_.emplace_back(VehicleBridgeSystem::make_probes(reference.beam(), v.spec));
    std::vector<bool> applies;
    for (const std::string& s : plan_.signals)
      applies.push_back(catalogues_.back().find(s) != nullptr);
    applies_.push_back(applies);
  }
  for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
    bool any = false;
    for (const auto& a : applies_) any = any || a[j];
    if (!any)
      throw SpecError(ParameterId::ensemble_signals, plan_.signals[j],
                      "is a signal of none of the plan's vehicles");
  }
  for (double z : plan_.damping_ratios) bridges_.push_back(reference.with_damping_ratio(z));
  f1_hz_ = reference.fundamental_frequency_hz();
  const SpectralAnalyzer analyzer(psd_, base_.solver.dt);
  frequency_grid_ = analyzer.output_frequencies();
  analyzer.check_band_resolved(band());
  // Every signal's window must fit the DFT at every nominal speed (a speed drawn lower by the
  // scatter can still make one sample's window too long: that sample fails, naming psd.n_fft).
  for (std::size_t v = 0; v < plan_.vehicles.size(); ++v) {
    for (double speed : plan_.speeds) {
      Scenario s = base_;
      s.load = plan_.vehicles[v].spec;
      s.motion.speed = speed;
      const CrossingGeometry g = crossing_geometry(s);
      for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
        if (!applies_[v][j]) continue;
        const auto [t0, t1] = window_times(g, catalogues_[v].find(plan_.signals[j])->window);
        const double n = std::floor((t1 - t0) / base_.solver.dt + 1e-9) + 1;
        if (n > static_cast<double>(psd_.n_fft))
          throw SpecError(ParameterId::psd_n_fft, std::to_string(psd_.n_fft),
                          "must be at least the longest signal window (" + plan_.signals[j] +
                              " of " + plan_.vehicles[v].name + " at " + format_number(speed) +
                              " m/s: " + format_number(n) + " samples)");
      }
    }
  }
  // One road coverage for every vehicle and speed: the same seed gives the same road for all.
  double dx = 0.01;
  for (const EnsembleRoad& r : plan_.roads) {
    if (const auto* iso = std::get_if<Iso8608RoadSource>(&r.source)) dx = iso->iso.dx;
    if (const auto* measured = std::get_if<MeasuredRoadSource>(&r.source)) dx = measured->dx;
  }
  const double pad = 0.5 * base_.road.footprint + 2 * dx;
  path_begin_ = base_.motion.start - longest - pad;
  path_end_ =
      base_.beam.total_length() + longest + pad + 1.0;  // the front axle when the rear exits
}

Ensemble::~Ensemble() = default;

void Ensemble::WorkspaceDeleter::operator()(Workspace* w) const { delete w; }

Ensemble::WorkspacePtr Ensemble::make_workspace() const {
  return WorkspacePtr(new Workspace(psd_, base_.solver.dt));
}

SampleResult Ensemble::run_sample(std::size_t index, HistoryTable* history) const {
  return run_sample(index, *make_workspace(), history);
}

SampleResult Ensemble::run_sample(std::size_t index, Workspace& workspace,
                                  HistoryTable* history) const {
  const SampleSpec spec = sample(index);
  SampleResult result;
  result.index = index;
  const std::size_t n_signals = plan_.signals.size();
  result.band_power.assign(n_signals, nan);
  result.rms.assign(n_signals, nan);
  result.psd.assign(n_signals, {});
  NormalSource normal(splitmix64(plan_.seed ^ splitmix64(index)));
  try {
    Scenario s = base_;
    s.load = plan_.vehicles[spec.vehicle].spec;
    s.damping.damping_ratio = plan_.damping_ratios[spec.damping];
    s.motion.speed = plan_.speeds[spec.speed] + plan_.speed_scatter * normal();
    if (!(s.motion.speed > 0.0)) throw NumericalError("speed scatter drew a speed <= 0");
    result.driven_speed = s.motion.speed;

    std::unique_ptr<RoadProfile> road;
    const EnsembleRoad& plan_road = plan_.roads[spec.road];
    if (const auto* iso = std::get_if<Iso8608RoadSource>(&plan_road.source)) {
      auto& generator = workspace.generators[spec.road];
      if (!generator) {
        Iso8608Spec range = iso->iso;
        range.x_begin = path_begin_;
        range.x_end = path_end_;
        generator = std::make_unique<Iso8608Generator>(range);
      }
      SampledProfile profile = generator->generate(spec.road_seed);
      road = s.road.footprint > 0
                 ? std::make_unique<SampledProfile>(moving_average(profile, s.road.footprint))
                 : std::make_unique<SampledProfile>(std::move(profile));
    } else {
      s.road.source = plan_road.source;
      road = make_road_profile(s.road, path_begin_, path_end_);
    }

    // Every signal's window starts when the front axle reaches the bridge: the approach rows are
    // not kept (unless the user keeps histories), which saves most of the history's memory traffic.
    const double record_from =
        plan_.keep_histories ? 0.0 : std::max(0.0, (-1.0 - s.motion.start) / s.motion.speed);
    CrossingResult crossing = simulate_crossing(bridges_[spec.damping], s, *road, record_from);
    HistoryTable& h = crossing.history;
    const SignalCatalogue& catalogue = catalogues_[spec.vehicle];
    // Sensor noise on each measured column (a derived signal is formed from noisy sources), in
    // the order of the column names, so the draws do not depend on the order of the signals.
    if (plan_.noise_rms > 0) {
      std::vector<std::string> measured;
      for (std::size_t j = 0; j < n_signals; ++j) {
        if (!applies_[spec.vehicle][j]) continue;
        const auto& sources = catalogue.find(plan_.signals[j])->sources;
        measured.insert(measured.end(), sources.begin(), sources.end());
      }
      std::sort(measured.begin(), measured.end());
      measured.erase(std::unique(measured.begin(), measured.end()), measured.end());
      for (const std::string& name : measured) {
        const std::size_t col = h.column_index(name);
        for (std::size_t i = 0; i < h.n_rows(); ++i) h(i, col) += plan_.noise_rms * normal();
      }
    }
    const CrossingGeometry geometry = crossing_geometry(s);
    const std::size_t n_bins = frequency_grid_.size();
    for (std::size_t j = 0; j < n_signals; ++j) {
      if (!applies_[spec.vehicle][j]) continue;
      const std::vector<double> x =
          extract_signal(h, geometry, *catalogue.find(plan_.signals[j]), s.solver.dt);
      const Spectrum& spectrum = workspace.analyzer.periodogram(x);
      result.band_power[j] = SpectralAnalyzer::band_power(spectrum, band());
      double ss = 0;
      for (double v : x) ss += v * v;
      result.rms[j] = std::sqrt(ss / static_cast<double>(x.size()));
      result.psd[j].assign(
          spectrum.density.begin(),
          spectrum.density.begin() + static_cast<long>(std::min(n_bins, spectrum.density.size())));
    }
    for (std::size_t j = 0; j < n_signals; ++j)
      if (applies_[spec.vehicle][j] &&
          !(std::isfinite(result.band_power[j]) && std::isfinite(result.rms[j])))
        throw NumericalError("the indicators of " + plan_.signals[j] + " are not finite");
    result.status = SampleStatus::ok;
    if (history) *history = std::move(h);
  } catch (const std::exception& e) {
    result.status = SampleStatus::failed;
    result.message = e.what();
  }
  return result;
}

void Ensemble::run(const std::vector<std::size_t>& indices, int n_threads,
                   const std::function<void(std::vector<SampleResult>&)>& on_chunk,
                   const std::atomic<bool>& stop) const {
  const int threads = n_threads > 0 ? n_threads : omp_get_max_threads();
  // Chunks of 32 samples per thread (~0.1 s of work): the journal is written between chunks,
  // outside the parallel loop, so an interruption loses at most one chunk of work.
  const std::size_t chunk = static_cast<std::size_t>(threads) * 32;
  std::vector<WorkspacePtr> workspaces;
  for (int t = 0; t < threads; ++t) workspaces.push_back(make_workspace());
  for (std::size_t begin = 0; begin < indices.size() && !stop.load(); begin += chunk) {
    const std::size_t end = std::min(indices.size(), begin + chunk);
    std::vector<SampleResult> results(end - begin);
#pragma omp parallel for schedule(dynamic) num_threads(threads)
    for (long k = static_cast<long>(begin); k < static_cast<long>(end); ++k) {
      Workspace& w = *workspaces[static_cast<std::size_t>(omp_get_thread_num())];
      results[static_cast<std::size_t>(k) - begin] =
          run_sample(indices[static_cast<std::size_t>(k)], w);
    }
    on_chunk(results);
  }
}

}  // namespace vbi
