#include "vbi/analysis/ensemble.hpp"

#include <omp.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>

#include "vbi/analysis/crossing.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/scenario.hpp"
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

std::vector<double> list_or(const Config& c, const std::string& key,
                            const std::string& fallback_key) {
  return c.has(key) ? c.number_list(key) : std::vector<double>{c.number(fallback_key)};
}

}  // namespace

struct Ensemble::Workspace {
  std::map<std::size_t, std::unique_ptr<Iso8608Generator>> generators;  ///< by road-class index
};

SampleSpec EnsemblePlan::sample(std::size_t i, unsigned long base_road_seed) const {
  SampleSpec s;
  s.index = i;
  s.profile = i % n_profiles;
  i /= n_profiles;
  s.damping = i % damping_ratios.size();
  i /= damping_ratios.size();
  s.speed = i % speeds.size();
  i /= speeds.size();
  s.road_class = i % road_classes.size();
  s.vehicle = i / road_classes.size();
  s.road_seed = base_road_seed + s.profile;
  return s;
}

EnsemblePlan read_ensemble_plan(const Config& c) {
  EnsemblePlan p;
  p.vehicles = c.has("ensemble.vehicles") ? c.text_list("ensemble.vehicles")
                                          : std::vector<std::string>{c.text("vehicle.model")};
  for (const std::string& v : p.vehicles)
    if (v != "quarter_car" && v != "half_car" && v != "multi_axle")
      throw InputError("ensemble.vehicles", v,
                       "each vehicle must be quarter_car, half_car or multi_axle");
  if (c.text("road.profile") == "iso8608") {
    p.road_classes = c.has("ensemble.road_classes")
                         ? c.text_list("ensemble.road_classes")
                         : std::vector<std::string>{c.text("road.class")};
    for (const std::string& k : p.road_classes) {
      if (k.size() != 1)
        throw InputError("ensemble.road_classes", k, "each class must be one of A..H");
      iso8608_class_level(k[0]);
    }
    if (c.has("road.psd_level") && p.road_classes.size() > 1)
      throw InputError("ensemble.road_classes", c.text("ensemble.road_classes"),
                       "road.psd_level fixes one level; give either it or several classes");
  } else {
    if (c.has("ensemble.road_classes"))
      throw InputError("ensemble.road_classes", c.text("ensemble.road_classes"),
                       "needs road.profile = iso8608");
    p.road_classes = {c.text("road.profile")};
  }
  p.speeds = list_or(c, "ensemble.speeds", "vehicle.speed");
  for (double v : p.speeds)
    if (!(v > 0))
      throw InputError("ensemble.speeds", format_number(v), "every speed must be > 0 [m/s]");
  p.damping_ratios = c.number_list("ensemble.damping_ratios");
  for (std::size_t i = 0; i < p.damping_ratios.size(); ++i) {
    const double z = p.damping_ratios[i];
    if (!(z >= 0.0 && z < 1.0))
      throw InputError("ensemble.damping_ratios", format_number(z),
                       "every ratio must satisfy 0 <= zeta < 1");
    if (i > 0 && !(z > p.damping_ratios[i - 1]))
      throw InputError("ensemble.damping_ratios", c.text("ensemble.damping_ratios"),
                       "must increase strictly (the first is the reference level)");
  }
  if (p.damping_ratios.size() < 2)
    throw InputError("ensemble.damping_ratios",
                     c.has("ensemble.damping_ratios") ? c.text("ensemble.damping_ratios") : "",
                     "give at least two damping levels (the first is the reference)");
  const long n = c.integer("ensemble.profiles");
  if (n < 1)
    throw InputError("ensemble.profiles", c.text("ensemble.profiles"), "must be an integer >= 1");
  p.n_profiles = static_cast<std::size_t>(n);
  if (c.has("ensemble.signals")) {
    p.signals = c.text_list("ensemble.signals");
  } else {
    p.signals = {"axle1_acc"};
    for (const std::string& v : p.vehicles)
      if (v != "quarter_car") {
        p.signals.push_back("axle_difference");
        break;
      }
  }
  if (p.signals.empty()) throw InputError("ensemble.signals", "", "give at least one signal");
  p.noise_rms = c.number("ensemble.noise");
  if (!(p.noise_rms >= 0))
    throw InputError("ensemble.noise", c.text("ensemble.noise"), "must be >= 0 (RMS, signal unit)");
  p.speed_scatter = c.number("ensemble.speed_scatter");
  if (!(p.speed_scatter >= 0))
    throw InputError("ensemble.speed_scatter", c.text("ensemble.speed_scatter"),
                     "must be >= 0 [m/s]");
  const long seed = c.integer("ensemble.seed");
  if (seed < 0)
    throw InputError("ensemble.seed", c.text("ensemble.seed"), "must be an integer >= 0");
  p.seed = static_cast<unsigned long>(seed);
  const std::string keep = c.text("ensemble.keep_histories");
  if (keep != "true" && keep != "false")
    throw InputError("ensemble.keep_histories", keep, "must be true or false");
  p.keep_histories = keep == "true";
  return p;
}

Ensemble::Ensemble(const Config& config, EnsemblePlan plan)
    : config_(config),
      plan_(std::move(plan)),
      base_(read_scenario(config)),
      psd_(read_psd_settings(config)) {
  if (plan_.n_samples() == 0) throw InputError("ensemble", "", "the plan is empty");
  double longest = 0.0;
  for (const std::string& model : plan_.vehicles) {
    Config c = config_;
    c.set("vehicle.model", model);
    vehicles_.push_back(read_vehicle_spec(c));
    const auto& axles = vehicles_.back().axles;
    longest = std::max(longest, axles.front().offset - axles.back().offset);
  }
  // Which signals each vehicle has (axle_difference needs two axles; axle3_* three, ...).
  for (const VehicleSpec& v : vehicles_) {
    const std::vector<std::string> columns =
        VehicleBridgeSystem::output_columns_for(v.pitch, static_cast<int>(v.axles.size()));
    std::vector<bool> applies;
    for (const std::string& s : plan_.signals) applies.push_back(is_signal_name(s, columns));
    applies_.push_back(applies);
  }
  for (std::size_t j = 0; j < plan_.signals.size(); ++j) {
    bool any = false;
    for (const auto& a : applies_) any = any || a[j];
    if (!any)
      throw InputError("ensemble.signals", plan_.signals[j],
                       "is a signal of none of the plan's vehicles");
  }
  const Bridge reference(base_.beam, base_.damping);
  for (double z : plan_.damping_ratios) bridges_.push_back(reference.with_damping_ratio(z));
  f1_hz_ = reference.fundamental_frequency_hz();
  frequency_grid_ = make_frequency_grid();
  check_band_resolved(base_.solver.dt, f1_hz_, psd_);
  // One road coverage for every vehicle and speed: the same seed gives the same road for all.
  const double pad = 0.5 * base_.road.footprint + 2 * base_.road.iso.dx;
  path_begin_ = base_.motion.start - longest - pad;
  path_end_ =
      base_.beam.total_length() + longest + pad + 1.0;  // the front axle when the rear exits
  if (base_.solver.end_time)
    throw InputError("solver.end", config.text("solver.end"),
                     "an ensemble runs every crossing to its exit (solver.end = exit)");
}

std::vector<double> Ensemble::make_frequency_grid() const {
  std::vector<double> f;
  const double df = 1.0 / (base_.solver.dt * static_cast<double>(psd_.n_fft));
  for (std::size_t k = 0; k <= psd_.n_fft / 2 && k * df <= psd_.max_frequency_hz; ++k)
    f.push_back(k * df);
  return f;
}

SampleResult Ensemble::run_sample(std::size_t index, HistoryTable* history) const {
  Workspace workspace;
  return run_sample(index, workspace, history);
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
    s.model = plan_.vehicles[spec.vehicle];
    s.vehicle = vehicles_[spec.vehicle];
    s.damping.damping_ratio = plan_.damping_ratios[spec.damping];
    s.motion.speed = plan_.speeds[spec.speed] + plan_.speed_scatter * normal();
    if (!(s.motion.speed > 0.0)) throw NumericalError("speed scatter drew a speed <= 0");
    result.speed = s.motion.speed;

    std::unique_ptr<RoadProfile> road;
    if (s.road.profile == "iso8608") {
      auto& generator = workspace.generators[spec.road_class];
      if (!generator) {
        Iso8608Spec iso = s.road.iso;
        if (!config_.has("road.psd_level"))
          iso.psd_level = iso8608_class_level(plan_.road_classes[spec.road_class][0]);
        iso.x_begin = path_begin_;
        iso.x_end = path_end_;
        generator = std::make_unique<Iso8608Generator>(iso);
      }
      SampledProfile profile = generator->generate(spec.road_seed);
      road = s.road.footprint > 0
                 ? std::make_unique<SampledProfile>(moving_average(profile, s.road.footprint))
                 : std::make_unique<SampledProfile>(std::move(profile));
    } else {
      s.road.iso.seed = spec.road_seed;
      road = make_road_profile(s.road, path_begin_, path_end_);
    }

    // Every signal's window starts when the front axle reaches the bridge: the approach rows are
    // not kept (unless the user keeps histories), which saves most of the history's memory traffic.
    const double record_from =
        plan_.keep_histories ? 0.0 : std::max(0.0, (-1.0 - s.motion.start) / s.motion.speed);
    CrossingResult crossing = simulate_crossing(bridges_[spec.damping], s, *road, record_from);
    HistoryTable& h = crossing.history;
    // Sensor noise on each measured signal (an axle difference is formed from noisy axles).
    if (plan_.noise_rms > 0) {
      std::vector<std::string> measured;
      for (std::size_t j = 0; j < n_signals; ++j) {
        if (!applies_[spec.vehicle][j]) continue;
        if (plan_.signals[j] == "axle_difference") {
          measured.push_back("axle1_acc");
          measured.push_back("axle" + std::to_string(s.vehicle.axles.size()) + "_acc");
        } else {
          measured.push_back(plan_.signals[j]);
        }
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
      const std::vector<double> x = extract_signal(h, geometry, plan_.signals[j], s.solver.dt);
      const Spectrum spectrum = periodogram(
          x, 1.0 / s.solver.dt, PsdOptions{psd_.window, std::max(psd_.n_fft, x.size()), true});
      result.band_power[j] =
          band_power(spectrum, f1_hz_ - psd_.band_half_width_hz, f1_hz_ + psd_.band_half_width_hz);
      double ss = 0;
      for (double v : x) ss += v * v;
      result.rms[j] = std::sqrt(ss / static_cast<double>(x.size()));
      result.psd[j].assign(
          spectrum.density.begin(),
          spectrum.density.begin() + static_cast<long>(std::min(n_bins, spectrum.density.size())));
    }
    result.status = "ok";
    if (history) *history = std::move(h);
  } catch (const std::exception& e) {
    result.status = "failed";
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
  std::vector<Workspace> workspaces(static_cast<std::size_t>(threads));
  for (std::size_t begin = 0; begin < indices.size() && !stop.load(); begin += chunk) {
    const std::size_t end = std::min(indices.size(), begin + chunk);
    std::vector<SampleResult> results(end - begin);
#pragma omp parallel for schedule(dynamic) num_threads(threads)
    for (long k = static_cast<long>(begin); k < static_cast<long>(end); ++k) {
      Workspace& w = workspaces[static_cast<std::size_t>(omp_get_thread_num())];
      results[static_cast<std::size_t>(k) - begin] =
          run_sample(indices[static_cast<std::size_t>(k)], w);
    }
    on_chunk(results);
  }
}

}  // namespace vbi
