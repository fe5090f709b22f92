#pragma once
/// \file
/// Monte Carlo ensembles: vehicles × road classes × speeds × bridge damping levels × road
/// profiles, each sample one crossing reduced to summaries (band power, RMS, PSD of each signal).
///
/// Determinism: sample i depends only on the plan and i — its road seed is road.seed + profile
/// index (the same road for every damping level, vehicle and speed: a paired design), its
/// sensor-noise and speed-scatter draws come from a generator seeded by (ensemble.seed, i). So
/// results are identical for any number of threads and any order of evaluation.
///
/// Threads: OpenMP `parallel for schedule(dynamic)`; the bridges (one per damping level) are
/// shared read-only; each thread owns its profile generators and every sample its own solver
/// workspace (CHOLMOD common and factor), so no solver state is shared.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "vbi/analysis/scenario.hpp"
#include "vbi/analysis/signals.hpp"
#include "vbi/io/config.hpp"
#include "vbi/structure/bridge.hpp"

namespace vbi {

/// One sample's coordinates in the plan.
struct SampleSpec {
  std::size_t index = 0;
  std::size_t vehicle = 0, road_class = 0, speed = 0, damping = 0, profile = 0;  ///< plan indices
  unsigned long road_seed = 0;
};

struct EnsemblePlan {
  std::vector<std::string> vehicles;  ///< vehicle models (quarter_car, half_car, multi_axle)
  std::vector<std::string>
      road_classes;                    ///< ISO 8608 classes; for road.profile = smooth: {"smooth"}
  std::vector<double> speeds;          ///< nominal speeds [m/s]
  std::vector<double> damping_ratios;  ///< ζ levels, ascending; the first is the reference
  std::size_t n_profiles = 20;         ///< road realisations per level
  std::vector<std::string> signals;    ///< signals analysed (history columns, axle_difference)
  double noise_rms = 0.0;              ///< white sensor noise on each measured signal [signal unit]
  double speed_scatter = 0.0;          ///< RMS scatter of the speed about its nominal value [m/s]
  unsigned long seed = 1;              ///< base seed of noise and speed scatter
  bool keep_histories = false;

  std::size_t n_samples() const {
    return vehicles.size() * road_classes.size() * speeds.size() * damping_ratios.size() *
           n_profiles;
  }
  /// Sample i: profile index fastest, then damping, speed, road class, vehicle.
  SampleSpec sample(std::size_t i, unsigned long base_road_seed) const;
};

/// Reads the `ensemble.*` keys (and their defaults from vehicle.model, vehicle.speed, road.class).
/// Throws InputError for an empty plan, a negative count, ζ ≥ 1, unknown signals ...
EnsemblePlan read_ensemble_plan(const Config& config);

struct SampleResult {
  std::size_t index = 0;
  std::string status = "pending";  ///< ok, failed
  std::string message;             ///< why it failed
  double speed = 0.0;              ///< the speed actually driven [m/s]
  std::vector<double> band_power;  ///< per plan signal [unit²]; NaN where the signal does not apply
  std::vector<double> rms;         ///< per plan signal [unit]
  std::vector<std::vector<double>>
      psd;  ///< per plan signal, density on the common grid (empty if n/a)
};

class Ensemble {
 public:
  /// Builds the base scenario, one vehicle spec per plan vehicle and one bridge per damping level.
  Ensemble(const Config& config, EnsemblePlan plan);

  const EnsemblePlan& plan() const { return plan_; }
  const Scenario& base_scenario() const { return base_; }
  const PsdSettings& psd_settings() const { return psd_; }
  double f1_hz() const { return f1_hz_; }
  const std::vector<double>& frequency_grid() const { return frequency_grid_; }  ///< [Hz], PSD rows
  SampleSpec sample(std::size_t i) const { return plan_.sample(i, base_.road.iso.seed); }
  /// Whether `signal` applies to plan vehicle v.
  bool applies(std::size_t signal, std::size_t vehicle) const { return applies_[vehicle][signal]; }

  /// Runs the samples `indices` on `n_threads` threads (0 = OpenMP default), in chunks; after each
  /// chunk, outside the parallel region, `on_chunk(results of the chunk)` is called on the calling
  /// thread (journal, progress). Stops early, after the current chunk, once `stop` is set.
  void run(const std::vector<std::size_t>& indices, int n_threads,
           const std::function<void(std::vector<SampleResult>&)>& on_chunk,
           const std::atomic<bool>& stop) const;

  /// Per-thread scratch: ISO 8608 generators (FFT plans) by road class.
  struct Workspace;
  /// One sample (thread-safe with one workspace per thread). If `history` is non-null the
  /// (noisy) history is kept there.
  SampleResult run_sample(std::size_t index, Workspace& workspace,
                          HistoryTable* history = nullptr) const;
  SampleResult run_sample(std::size_t index, HistoryTable* history = nullptr) const;

 private:
  Config config_;
  EnsemblePlan plan_;
  Scenario base_;
  PsdSettings psd_;
  std::vector<VehicleSpec> vehicles_;
  std::vector<Bridge> bridges_;  ///< one per damping level
  std::vector<std::vector<bool>> applies_;
  double f1_hz_ = 0.0;
  std::vector<double> frequency_grid_;
  std::vector<double> make_frequency_grid() const;
  double path_begin_ = 0.0, path_end_ = 0.0;  ///< road coverage [m], every vehicle
};

}  // namespace vbi
