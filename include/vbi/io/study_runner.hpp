#pragma once
/// \file
/// A study run into its output folder (docs/interface.md, "Files"), the one driver behind
/// `vbi study --out DIR` in one process and the Python module's vbi.study(keys, out=DIR): the
/// folder checked and prepared (a new study, or `resume` of an interrupted one), locked for the
/// run, every finished chunk stored (io/study_store), then the outputs and manifest.json written.
/// Both callers go through it, so that their folders are the same bytes (manifest.json's times
/// and hosts aside).
///
/// The pieces are public for the MPI path of `vbi study` (app/mpi_driver), which prepares and
/// finishes the folder on rank 0 with them and runs the samples on every rank in between.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vbi/analysis/study.hpp"
#include "vbi/core/progress.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/folder_lock.hpp"
#include "vbi/io/study_manifest.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/io/study_store.hpp"

namespace vbi {

/// What to run into which folder (the command line's --out, --resume, --overwrite, --threads,
/// --part / --indices).
struct StudyFolderOptions {
  std::string folder;
  bool resume = false;     ///< continue the study in `folder` (its plan.json must be this plan)
  bool overwrite = false;  ///< replace a study in `folder` (else a folder holding one is refused)
  int threads = 0;         ///< OpenMP threads (0: the default)
  /// The global indices to run (empty: every sample of the plan) and their description in
  /// manifest.json ("all", "part k/N", "indices LIST"). Only a run of every sample writes the
  /// outputs; a part writes its stores and manifest.json.
  std::vector<std::size_t> selected;
  std::string selection = "all";
  /// When the work began (manifest.json's wall_time_s counts from here).
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

/// Hooks of the run, each optional; called on the calling thread.
struct StudyFolderHooks {
  /// A line for the user (stderr on the command line): a resumed folder's unreadable spectra file.
  std::function<void(const std::string&)> note;
  /// After the folder is prepared, before the first sample runs: the samples to run, of how
  /// many selected, how many of them were done already.
  std::function<void(std::size_t to_run, std::size_t selected, std::size_t already_done)> started;
  /// After each chunk is stored (journal fsynced): its samples.
  std::function<void(std::size_t n)> chunk_stored;
  /// After the last chunk (or the interruption), before the outputs are written.
  std::function<void()> finished_running;
  /// The phases of the outputs (reading the records, samples.csv, spectra quantiles, ...).
  ProgressCallback output_phases;
};

/// A prepared folder: locked (for this object's life), what is done, what is left.
struct PreparedStudyFolder {
  std::unique_ptr<FolderLock> lock;
  std::vector<std::size_t> todo;  ///< in Study::road_order
  std::size_t already_done = 0;   ///< of the selection, done before (resume)
};

/// Checks and prepares `options.folder` for `study` (plan text `plan_json`, keys `config`, read
/// as `input`): a new study refuses a folder holding a study (unless `overwrite`) or a run,
/// before anything is created in it, then removes an older study's files and writes plan.json
/// and keys.json; a resume refuses a folder without this plan, writes keys.json again if it no
/// longer gives the plan, and collects what its stores hold, every record verified (a cut last
/// journal line repaired; damaged records, unreadable spectra files and kept histories that fail
/// their checksum reported to `note`: those samples run again).
PreparedStudyFolder prepare_study_folder(const StudyFolderOptions& options, const Config& config,
                                         const std::string& plan_json, const Study& study,
                                         const StudyInput& input,
                                         const std::function<void(const std::string&)>& note);

/// How the plan keeps its histories: `ensemble.history_format`, `.history_compression`, on
/// `threads` threads.
HistoryOptions history_options(const StudyInput& input, int threads);

/// The store one process writes into the folder (`writer`: "main", or "rank<r>" under MPI), with
/// the plan's history and spectra options.
std::unique_ptr<StudyStoreWriter> make_study_store(const std::string& folder,
                                                   const std::string& writer, const Study& study,
                                                   const StudyInput& input, int threads);

/// The run's processes, for manifest.json.
struct StudyFolderWriters {
  int n_ranks = 1;
  std::vector<std::string> hosts;  ///< one per rank
  double cpu_time_s = 0.0;         ///< every rank's, before the outputs
};

/// What a run left in its folder.
struct StudyFolderReport {
  StudyManifest manifest;        ///< as written to manifest.json
  bool wrote_outputs = false;    ///< a run of every sample: samples.csv ... answer.csv written
  StudyOutputTexts texts;        ///< summary.json's and answer.md's text (wrote_outputs)
  std::string first_failure;     ///< the message of the first failed sample, if any
  std::size_t n_to_run = 0;      ///< samples this session had to run
  std::size_t n_run = 0;         ///< samples this session ran (this process)
  double run_wall_s = 0.0;       ///< how long the samples took [s]
};

/// Collects every store of the folder, writes the outputs (when `options` selects every sample)
/// and manifest.json (written last, `interrupted` in it).
StudyFolderReport finish_study_folder(const StudyFolderOptions& options, const Study& study,
                                      const StudyInput& input, const std::string& plan_json,
                                      const StudyFolderWriters& writers, bool interrupted,
                                      const ProgressCallback& phases = {});

/// Throws NumericalError when every done sample failed (after the folder is written).
void check_some_sample_ok(const StudyFolderReport& report, const std::string& folder);

/// The whole run in this process: prepare_study_folder, the samples to run in chunks of
/// Study::chunk_size(threads) stored as they finish until `stop` is set (checked before every
/// chunk), finish_study_folder. A stopped run is not an error: the report's manifest says
/// `interrupted`, and a resume continues it. The caller then calls check_some_sample_ok (the
/// command line prints the answer first).
StudyFolderReport run_study_folder(const StudyFolderOptions& options, const Config& config,
                                   const StudyInput& input, const Study& study,
                                   const std::atomic<bool>& stop, const StudyFolderHooks& hooks = {});

}  // namespace vbi
