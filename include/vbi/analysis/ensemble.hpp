#pragma once
/// \file
/// Monte Carlo ensembles: vehicles × road classes × speeds × bridge damping levels × road
/// profiles, each sample one crossing reduced to summaries (band power, RMS, PSD of each signal).
///
/// Determinism: sample i depends only on the plan and i — its road seed is base_road_seed +
/// profile index (the same road for every damping level, vehicle and speed: a paired design), its
/// sensor-noise and speed-scatter draws come from a generator seeded by (seed, i). So results are
/// identical for any number of threads and any order of evaluation.
///
/// Threads: OpenMP `parallel for schedule(dynamic)`; the bridges (one per damping level) are
/// shared read-only; each thread owns its profile generators and spectral analyzer, and every
/// sample its own solver workspace (CHOLMOD common and factor), so no solver state is shared.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/scenario.hpp"
#include "vbi/analysis/signal_catalogue.hpp"
#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/structure/bridge.hpp"

namespace vbi {

/// A vehicle of the plan: its label (the preset name) and its data.
struct EnsembleVehicle {
  std::string name;
  VehicleSpec spec;
};

/// A road of the plan: its label (an ISO 8608 class letter, smooth, file) and its source; an
/// ISO 8608 source gets the sample's seed and the plan's path.
struct EnsembleRoad {
  std::string label;
  RoadSource source;
};

/// One sample's coordinates in the plan.
struct SampleSpec {
  std::size_t index = 0;
  std::size_t vehicle = 0, road = 0, speed = 0, damping = 0, profile = 0;  ///< plan indices
  unsigned long road_seed = 0;
};

struct EnsemblePlan {
  std::vector<EnsembleVehicle> vehicles;
  std::vector<EnsembleRoad> roads;
  std::vector<double> speeds;  ///< nominal speeds [m/s]
  /// ζ levels, ascending; the first is the reference (default: the seed study's six levels).
  std::vector<double> damping_ratios{0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
  std::size_t n_profiles = 20;       ///< road realisations per level
  unsigned long base_road_seed = 1;  ///< profile i uses seed base_road_seed + i
  std::vector<std::string> signals;  ///< signals analysed (catalogue names)
  double noise_rms = 0.0;            ///< white sensor noise on each measured signal [signal unit]
  double speed_scatter = 0.0;        ///< RMS scatter of the speed about its nominal value [m/s]
  unsigned long seed = 1;            ///< base seed of noise and speed scatter
  bool keep_histories = false;

  std::size_t n_samples() const {
    return vehicles.size() * roads.size() * speeds.size() * damping_ratios.size() * n_profiles;
  }
  /// Sample i: profile index fastest, then damping, speed, road, vehicle.
  SampleSpec sample(std::size_t i) const;
};

enum class SampleStatus { pending, ok, failed };
const char* to_string(SampleStatus status);  ///< pending, ok, failed

struct SampleResult {
  std::size_t index = 0;
  SampleStatus status = SampleStatus::pending;
  std::string message;             ///< why it failed
  double driven_speed = 0.0;       ///< the speed actually driven [m/s]
  std::vector<double> band_power;  ///< per plan signal [unit²]; NaN where the signal does not apply
  std::vector<double> rms;         ///< per plan signal [unit]
  std::vector<std::vector<double>> psd;  ///< per plan signal, density on the grid (empty if n/a)
};

class Ensemble {
 public:
  /// `base` gives the bridge, motion start, road footprint and solver; `psd` the spectra. Builds
  /// one bridge per damping level. Throws SpecError for a plan the crossings cannot run
  /// (solver.end not at the exit, a band above Nyquist, a signal of none of the vehicles, a
  /// window longer than psd.n_fft at a nominal speed).
  Ensemble(const Scenario& base, const PsdSettings& psd, EnsemblePlan plan);
  ~Ensemble();

  const EnsemblePlan& plan() const { return plan_; }
  const Scenario& base_scenario() const { return base_; }
  const PsdSettings& psd_settings() const { return psd_; }
  double f1_hz() const { return f1_hz_; }
  FrequencyBand band() const { return band_around(f1_hz_, psd_); }
  const std::vector<double>& frequency_grid() const { return frequency_grid_; }  ///< [Hz]
  SampleSpec sample(std::size_t i) const { return plan_.sample(i); }
  /// Whether plan signal `signal` applies to plan vehicle `vehicle`.
  bool applies(std::size_t signal, std::size_t vehicle) const { return applies_[vehicle][signal]; }

  /// Runs the samples `indices` on `n_threads` threads (0 = OpenMP default), in chunks; after each
  /// chunk, outside the parallel region, `on_chunk(results of the chunk)` is called on the calling
  /// thread (journal, progress). Stops early, after the current chunk, once `stop` is set.
  void run(const std::vector<std::size_t>& indices, int n_threads,
           const std::function<void(std::vector<SampleResult>&)>& on_chunk,
           const std::atomic<bool>& stop) const;

  /// Per-thread scratch: ISO 8608 generators (FFT plans) by road, the spectral analyzer.
  struct Workspace;
  struct WorkspaceDeleter {
    void operator()(Workspace* w) const;
  };
  using WorkspacePtr = std::unique_ptr<Workspace, WorkspaceDeleter>;
  WorkspacePtr make_workspace() const;
  /// One sample (thread-safe with one workspace per thread). If `history` is non-null the
  /// (noisy) history is kept there.
  SampleResult run_sample(std::size_t index, Workspace& workspace,
                          HistoryTable* history = nullptr) const;
  SampleResult run_sample(std::size_t index, HistoryTable* history = nullptr) const;

 private:
  EnsemblePlan plan_;
  Scenario base_;
  PsdSettings psd_;
  std::vector<Bridge> bridges_;              ///< one per damping level
  std::vector<SignalCatalogue> catalogues_;  ///< one per plan vehicle
  std::vector<std::vector<bool>> applies_;
  double f1_hz_ = 0.0;
  std::vector<double> frequency_grid_;
  double path_begin_ = 0.0, path_end_ = 0.0;  ///< road coverage [m], every vehicle
};

}  // namespace vbi
