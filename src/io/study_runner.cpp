#include "vbi/io/study_runner.hpp"

#include <filesystem>

#include "vbi/core/error.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/journal.hpp"
#include "vbi/io/study_folder.hpp"

namespace vbi {
namespace {

std::vector<std::size_t> selection_of(const StudyFolderOptions& options, const Study& study) {
  if (!options.selected.empty()) return options.selected;
  std::vector<std::size_t> all(study.plan().n_samples());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

bool whole(const StudyFolderOptions& options) { return options.selection == "all"; }

/// For a resume: by global index, whether a kept history of the sample is intact in `folder`
/// (empty when the plan keeps none in HDF5). The journal counts a sample as finished only with
/// its kept history on disk: a finished sample whose history no file holds intact runs again (its
/// record stays the one counted; the run again gives the same values and a history that reads).
std::vector<bool> intact_histories(const std::string& folder, const Study& study,
                                   const StudyInput& input, const CollectedSamples& done,
                                   const std::vector<std::size_t>& selected,
                                   const std::function<void(const std::string&)>& note) {
  if (!study.plan().keep_histories || history_options(input, 1).format != HistoryFormat::hdf5)
    return {};
  KeptHistories kept = kept_histories({folder}, study.plan().n_samples());
  for (const std::string& problem : kept.unreadable)
    if (note) note(problem + "; skipped");
  std::size_t n_lost = 0;
  std::string first_lost;
  for (std::size_t i : selected) {
    if (done.table.status(i) != SampleStatus::ok || kept.intact[i]) continue;
    if (n_lost++ > 0) continue;
    const auto why = kept.damaged.find(i);
    first_lost =
        why != kept.damaged.end() ? why->second : "sample " + std::to_string(i) + ": in no file";
  }
  if (n_lost > 0 && note)
    note(folder + "/histories: " +
         (n_lost == 1 ? "the kept history of 1 finished sample is"
                      : "the kept histories of " + std::to_string(n_lost) +
                            " finished samples are") +
         " damaged or missing (" + first_lost + "); " + (n_lost == 1 ? "it runs" : "they run") +
         " again");
  return std::move(kept.intact);
}

}  // namespace

HistoryOptions history_options(const StudyInput& input, int threads) {
  const RunSpec& sp = input.parameters;
  return HistoryOptions{
      sp.ensemble.history_format == "csv" ? HistoryFormat::csv : HistoryFormat::hdf5,
      sp.ensemble.history_compression, threads};
}

PreparedStudyFolder prepare_study_folder(const StudyFolderOptions& options, const Config& config,
                                         const std::string& plan_json, const Study& study,
                                         const StudyInput& input,
                                         const std::function<void(const std::string&)>& note) {
  const std::string& folder = options.folder;
  const std::vector<std::size_t> selected = selection_of(options, study);
  PreparedStudyFolder p;
  if (options.resume) {
    if (!std::filesystem::is_directory(folder))
      throw InputError("--resume", folder, "holds no plan.json: nothing to resume");
    // Checked before the lock is taken (a refused folder gets no .vbi.lock), and again under it
    // (another vbi may have replaced the study meanwhile).
    check_plan_file(folder, plan_json, "--resume");
    p.lock = std::make_unique<FolderLock>(folder);
    check_plan_file(folder, plan_json, "--resume");
    const CollectedSamples done = collect_samples({folder}, study, true, true);
    for (const std::string& problem : done.problems)
      if (note) note(problem + "; skipped (a sample without an intact record runs again)");
    const std::vector<bool> history_intact =
        intact_histories(folder, study, input, done, selected, note);
    for (std::size_t i : selected)
      if (done.table.done(i) && (history_intact.empty() || history_intact[i] ||
                                 done.table.status(i) != SampleStatus::ok))
        ++p.already_done;
      else
        p.todo.push_back(i);
    // keys.json is what vbi merge rebuilds the plan from: one that no longer gives this plan
    // (missing, damaged, edited) is written again from these keys, which give it. Last, so that
    // a resume refused above leaves it as it was.
    if (!keys_file_gives_plan(folder, plan_json)) {
      write_keys_file(folder, config);
      if (note) note(folder + "/keys.json did not give the folder's plan (missing or damaged): "
                     "written again from these keys");
    }
  } else {
    // Finished work is never lost: a folder holding a study (or a run) is refused, before
    // anything is created in it, unless overwrite replaces the study.
    check_new_study_folder(folder, "vbi study", options.overwrite);
    create_folder(folder);
    p.lock = std::make_unique<FolderLock>(folder);
    check_new_study_folder(folder, "vbi study", options.overwrite);  // under the lock
    // A new study: nothing of an older one stays to be mixed with it (every input has been
    // checked by now, so a refused plan leaves the folder as it was).
    remove_study_files(folder);
    write_plan_files(folder, plan_json, config);
    p.todo = selected;
  }
  p.todo = study.road_order(std::move(p.todo));  // the samples of one road close together
  return p;
}

std::unique_ptr<StudyStoreWriter> make_study_store(const std::string& folder,
                                                   const std::string& writer, const Study& study,
                                                   const StudyInput& input, int threads) {
  return std::make_unique<StudyStoreWriter>(folder, writer, study, Study::chunk_size(threads),
                                            history_options(input, threads),
                                            input.parameters.ensemble.spectra_compression);
}

StudyFolderReport finish_study_folder(const StudyFolderOptions& options, const Study& study,
                                      const StudyInput& input, const std::string& plan_json,
                                      const StudyFolderWriters& writers, bool interrupted,
                                      const ProgressCallback& phases) {
  const double cpu_outputs = process_cpu_seconds();
  const std::vector<std::size_t> selected = selection_of(options, study);
  const StudyPlan& plan = study.plan();
  StudyFolderReport report;
  // A resumed folder holds the stores of earlier sessions: verified again, so that a record the
  // preparation found damaged (and ran again) is not the one the outputs read.
  const CollectedSamples samples =
      collect_samples({options.folder}, study, false, options.resume, phases);
  if (whole(options)) {
    report.texts = write_outputs(options.folder, study, input, samples, options.threads, phases);
    report.wrote_outputs = true;
  }
  StudyManifest& m = report.manifest;
  m.plan_hash = plan_hash(plan_json);
  m.selection = options.selection;
  m.study_seed = plan.seed;
  m.road_seed = input.parameters.road.iso.seed;
  m.n_samples_planned = plan.n_samples();
  count_samples(samples, selected, m);
  m.n_ranks = writers.n_ranks;
  m.n_threads = options.threads;
  m.hosts = writers.hosts;
  m.cpu_time_s = writers.cpu_time_s + (process_cpu_seconds() - cpu_outputs);  // + the summary
  m.interrupted = interrupted;
  m.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - options.start).count();
  if (!m.failed.empty()) report.first_failure = samples.table.result(m.failed.front()).message;
  write_file_atomically((std::filesystem::path(options.folder) / "manifest.json").string(),
                        manifest_json(m));
  return report;
}

void check_some_sample_ok(const StudyFolderReport& report, const std::string& folder) {
  const StudyManifest& m = report.manifest;
  if (m.n_done > 0 && m.n_failed == m.n_done)
    throw NumericalError("every sample failed (outputs written to " + folder +
                         "); the first: " + report.first_failure);
}

StudyFolderReport run_study_folder(const StudyFolderOptions& options, const Config& config,
                                   const StudyInput& input, const Study& study,
                                   const std::atomic<bool>& stop, const StudyFolderHooks& hooks) {
  const double cpu_start = process_cpu_seconds();
  const std::string plan_json = ensemble_plan_json(config);
  const PreparedStudyFolder prepared =
      prepare_study_folder(options, config, plan_json, study, input, hooks.note);
  const std::size_t n_selected =
      options.selected.empty() ? study.plan().n_samples() : options.selected.size();
  if (hooks.started) hooks.started(prepared.todo.size(), n_selected, prepared.already_done);

  std::size_t n_run = 0;
  const auto run_start = std::chrono::steady_clock::now();
  {
    const std::unique_ptr<StudyStoreWriter> store =
        make_study_store(options.folder, "main", study, input, options.threads);
    study.run(
        prepared.todo, options.threads,
        [&](std::vector<SampleResult>& chunk) {
          store->append(chunk);  // spectra, kept histories, then the journal lines (the chunk,
                                 // and its histories, are dropped when Study::run takes the next)
          n_run += chunk.size();
          if (hooks.chunk_stored) hooks.chunk_stored(chunk.size());
        },
        stop);
  }
  const double run_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  if (hooks.finished_running) hooks.finished_running();

  StudyFolderWriters writers;
  writers.hosts = {host_name()};
  writers.cpu_time_s = process_cpu_seconds() - cpu_start;
  const bool interrupted = stop.load();
  StudyFolderReport report =
      finish_study_folder(options, study, input, plan_json, writers, interrupted,
                          hooks.output_phases);
  report.n_to_run = prepared.todo.size();
  report.n_run = n_run;
  report.run_wall_s = run_wall;
  return report;
}

}  // namespace vbi
