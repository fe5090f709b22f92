#pragma once
/// \file
/// A Monte Carlo study (analysis/study_plan.hpp): every sample one crossing of its cell's
/// scenario (with its random draws) over its replicate's road, seen through the sensors and
/// reduced to indicators (band power, RMS, identified peak frequency) and the PSD of each signal.
///
/// Determinism: sample i depends only on the plan and i. Its road seed is the cell's road.seed +
/// replicate (the same road for every condition level of its group: a paired design), and every
/// random number it uses comes from a stream seeded by (study seed, i, name of the draw): draws
/// of parameters "draw:<key>", sensor noise "noise:<column>". So results are identical for any
/// number of threads and any partition of the samples.
///
/// Shared structure: the bridges (one per distinct structure among the cells: beam and damping)
/// are built once and shared read-only; a sample whose draws change the structure builds its own.
/// Shared approaches: the samples of one replicate in cells that differ only in the bridge (the
/// plan's bridge_only axes and condition, over bridges of one length; draws, if any, of the bridge
/// only) drive the same vehicles at the same speeds over the same road before the bridge: run()
/// drives that approach once for them and hands it to each crossing (analysis/approach.hpp), the
/// same bits as each driving its own.
/// Threads: OpenMP `parallel for schedule(static)` over those groups of samples; each thread owns
/// its road generators and spectral analyzer; every crossing its solver state.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/scenario.hpp"
#include "vbi/analysis/signal_catalogue.hpp"
#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/analysis/study_plan.hpp"
#include "vbi/structure/bridge.hpp"

namespace vbi {
class Approach;
class BridgeSolver;
class RoadProfile;
}  // namespace vbi

namespace vbi {

enum class SampleStatus { pending, ok, failed };
const char* to_string(SampleStatus status);  ///< pending, ok, failed

struct SampleResult {
  std::size_t index = 0;
  SampleStatus status = SampleStatus::pending;
  std::string message;        ///< why it failed
  double driven_speed = 0.0;  ///< the speed actually driven [m/s]
  std::vector<double> draws;  ///< the value of each plan draw (the key's value, after scatter)
  /// Per plan signal and indicator (signal-major): NaN where the signal does not apply.
  std::vector<double> indicators;
  std::vector<std::vector<double>> psd;  ///< per plan signal, density on the grid (empty if n/a)
  /// The sensors' history of an ok sample when plan.keep_histories (recorded by the run that
  /// computed the indicators, on its thread), else null.
  std::shared_ptr<const HistoryTable> history;
  double indicator(std::size_t signal, std::size_t k, std::size_t n_indicators) const {
    return indicators[signal * n_indicators + k];
  }
};

class Study {
 public:
  /// The scenario of cell `cell` with the plan's draws set to `values` (one per plan draw, the
  /// key's final value). Called concurrently from the sample threads: must be thread-safe.
  using DrawnScenario =
      std::function<Scenario(std::size_t cell, const std::vector<double>& values)>;
  /// The nominal value of draw `draw` in cell `cell` (an additive draw scatters about it).
  using NominalValue = std::function<double(std::size_t cell, std::size_t draw)>;

  /// `cells[c]` is the scenario of cell c (plan.n_cells() of them); `drawn` and `nominal` are
  /// needed when the plan has draws. Throws SpecError for a plan the crossings cannot run
  /// (solver.end not at the exit, a band above Nyquist, a signal of no cell, a window longer than
  /// psd.n_fft), PreconditionError for inconsistent arguments.
  Study(StudyPlan plan, std::vector<Scenario> cells, const PsdSettings& psd,
        DrawnScenario drawn = {}, NominalValue nominal = {});
  ~Study();

  const StudyPlan& plan() const { return plan_; }
  const PsdSettings& psd_settings() const { return psd_; }
  const Scenario& cell_scenario(std::size_t cell) const { return cells_[cell]; }
  SampleCoordinates sample(std::size_t i) const { return plan_.sample(i); }
  /// f1 of the group's reference (first condition level) bridge [Hz].
  double reference_f1_hz(std::size_t group) const { return reference_f1_[group]; }
  /// Band power band: study.band, or the reference f1 ± psd.band_half_width (never the sample's
  /// own f1: a damaged bridge's f1 would tell the indicator the answer).
  FrequencyBand band(std::size_t group) const;
  /// Peak search band: study.search_band, or the reference f1 × [0.5, 1.5].
  FrequencyBand search_band(std::size_t group) const;
  /// The sensors' sample step [s]: 1 / study.sampling_rate, or the solver's dt.
  double sensor_dt() const { return sensor_dt_; }
  const std::vector<double>& frequency_grid() const { return frequency_grid_; }  ///< [Hz]
  /// Whether plan signal `signal` exists in cell `cell` (axle_difference needs two axles).
  bool applies(std::size_t signal, std::size_t cell) const { return applies_[cell][signal]; }
  /// The unit of plan signal `signal`.
  const std::string& signal_unit(std::size_t signal) const { return signal_units_[signal]; }
  /// Structures built: distinct bridges among the cells.
  std::size_t n_structures() const { return bridges_.size(); }
  /// The approach class of cell `cell`: the samples of one replicate in cells of one class drive
  /// the same approach, once (cells that differ only in bridge_only keys, over bridges of one
  /// length), when shares_approaches().
  std::size_t approach_class(std::size_t cell) const { return cell_approach_[cell]; }
  /// Whether samples share approaches at all: not when a key other than the bridge's is drawn.
  bool shares_approaches() const { return shares_approaches_; }

  /// Runs the samples `indices` on `n_threads` threads (0 = OpenMP default), in chunks; after each
  /// chunk, outside the parallel region, `on_chunk(results of the chunk)` is called on the calling
  /// thread (journal, progress). Stops early, after the current chunk, once `stop` is set. With
  /// plan.keep_histories every ok result carries its history (SampleResult::history).
  void run(const std::vector<std::size_t>& indices, int n_threads,
           const std::function<void(std::vector<SampleResult>&)>& on_chunk,
           const std::atomic<bool>& stop) const;

  /// Where the indices come from when they are not known up front (a scheduler: another MPI rank
  /// hands them out): each call returns the next indices to run, empty when there are no more.
  /// Called on the calling thread between chunks.
  using NextIndices = std::function<std::vector<std::size_t>()>;
  /// As run() above, over the indices `next` hands out, one call a chunk (in the caller's order:
  /// road_order() them for the road cache); the results are delivered to `on_chunk` in the
  /// order of the indices handed out.
  void run(const NextIndices& next, int n_threads,
           const std::function<void(std::vector<SampleResult>&)>& on_chunk,
           const std::atomic<bool>& stop) const;
  /// The samples a chunk of run() holds on `n_threads` threads (0 = OpenMP default).
  static std::size_t chunk_size(int n_threads);
  /// `indices` in the order run() takes them: by replicate, then by index, so that the samples
  /// that share a road (every level and cell of a replicate) run close together, each thread's
  /// road cache generates it once, and those that share an approach meet in one chunk. The
  /// results do not depend on the order.
  std::vector<std::size_t> road_order(std::vector<std::size_t> indices) const;

  /// Per-thread scratch: ISO 8608 generators (FFT plans), the spectral analyzer.
  struct Workspace;
  struct WorkspaceDeleter {
    void operator()(Workspace* w) const;
  };
  using WorkspacePtr = std::unique_ptr<Workspace, WorkspaceDeleter>;
  WorkspacePtr make_workspace() const;
  /// One sample (thread-safe with one workspace per thread). If `history` is non-null the
  /// sensors' history (resampled, noisy) is kept there.
  SampleResult run_sample(std::size_t index, Workspace& workspace,
                          HistoryTable* history = nullptr) const;
  SampleResult run_sample(std::size_t index, HistoryTable* history = nullptr) const;

 private:
  // The constructor's steps, in order.
  void set_sensor_rate();   ///< sensor_dt_ and the frequency grid; checks the cells' solver steps
  void build_bridges();     ///< one a distinct structure, and each group's reference f1
  void build_catalogues();  ///< each cell's signals; every plan signal must exist somewhere
  void check_bands_and_windows() const;  ///< resolved bands; every window fits psd.n_fft
  void set_road_coverage();     ///< path_begin_, path_end_, tail_time_: one road for every cell
  void set_approach_classes();  ///< cell_approach_, shares_approaches_

  // The stages of a sample, in the order run_sample takes them.
  Scenario sample_scenario(const SampleCoordinates& s, std::vector<double>& draws) const;
  struct SampleRoad {
    const RoadProfile* profile = nullptr;
    std::unique_ptr<RoadProfile> own;  ///< a road of this sample alone (not ISO 8608)
  };
  SampleRoad sample_road(const Scenario& s, std::size_t replicate, Workspace& workspace) const;
  /// A sample's scenario (drawn, run on past the exit for resampled sensors, its coverage
  /// checked), its road and the time its rows are recorded from [s]; sets result.draws and
  /// result.driven_speed.
  struct PreparedSample {
    Scenario scenario;
    SampleRoad road;
    double record_from = 0.0;  ///< [s]
  };
  PreparedSample prepare_sample(const SampleCoordinates& c, Workspace& workspace,
                                SampleResult& result) const;
  /// Throws NumericalError if the (drawn) vehicles leave the study's road coverage.
  void check_coverage(const Scenario& s) const;
  struct SampleBridge {
    const Bridge* bridge = nullptr;
    BridgeSolver* shared_solver = nullptr;  ///< the thread's, for a bridge of the cells
    std::unique_ptr<Bridge> own;            ///< a drawn structure of this sample alone
  };
  SampleBridge sample_bridge(const Scenario& s, std::size_t cell, Workspace& workspace) const;
  /// The recorded columns the cell's signals are formed from, in name order.
  std::vector<std::string> measured_columns(std::size_t cell) const;
  /// Every signal's indicators and spectrum from the sensed `record`, into `result`.
  void add_indicators(const HistoryTable& record, const Scenario& s, const SampleCoordinates& c,
                      Workspace& workspace, SampleResult& result) const;

  // The scheduler: the samples of a chunk that share an approach, run together.
  /// The approach one group of samples shares, and the length of the bridge it was driven to.
  struct SharedApproach;
  /// The positions in `indices` of the samples that share an approach (one replicate, one
  /// approach class: cell_approach_), a group each, in the order of their first sample; every
  /// sample alone when the plan shares none.
  std::vector<std::vector<std::size_t>> approach_groups(
      const std::vector<std::size_t>& indices) const;
  /// The approach of sample `index`'s crossing, driven for the samples it shares it with; none if
  /// that sample fails before or in it (then each meets its failure in its own run).
  std::unique_ptr<SharedApproach> shared_approach(std::size_t index, Workspace& workspace) const;
  /// The samples `group` (positions in `indices`) into `results`, one approach for them all.
  void run_group(const std::vector<std::size_t>& group, const std::vector<std::size_t>& indices,
                 Workspace& workspace, std::vector<SampleResult>& results) const;
  /// run_sample with the approach `shared` (may be null) where it is this sample's.
  SampleResult run_sample_with(std::size_t index, Workspace& workspace, HistoryTable* history,
                               const SharedApproach* shared) const;

  StudyPlan plan_;
  std::vector<Scenario> cells_;
  PsdSettings psd_;
  DrawnScenario drawn_;
  NominalValue nominal_;
  std::vector<Bridge> bridges_;              ///< distinct structures
  std::vector<std::size_t> cell_bridge_;     ///< cell -> bridges_ index
  std::vector<SignalCatalogue> catalogues_;  ///< one per cell
  std::vector<std::vector<bool>> applies_;   ///< cell -> signal
  std::vector<std::string> signal_units_;
  std::vector<double> reference_f1_;  ///< per group [Hz]
  double sensor_dt_ = 0.0;
  std::vector<double> frequency_grid_;
  double path_begin_ = 0.0, path_end_ = 0.0;  ///< road coverage [m], every cell
  double tail_time_ = 0.0;  ///< resampled sensors: the crossing runs this long past the exit [s]
  /// Cell -> its approach class: cells that differ only in bridge_only keys, over bridges of one
  /// length, share one (their samples of one replicate share the approach).
  std::vector<std::size_t> cell_approach_;
  bool shares_approaches_ = false;  ///< every draw is of the bridge only
};

/// Whether two scenarios have the same structure (beam and damping): then they share a bridge.
bool same_structure(const Scenario& a, const Scenario& b);

/// The distinct structure of each cell: 0, 1, ... in order of first appearance (cells of one
/// structure share one index, and so one bridge).
std::vector<std::size_t> structure_indices(const std::vector<Scenario>& cells);

}  // namespace vbi
