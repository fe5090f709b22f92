// `vbi merge --out DIR FOLDER...`: the outputs of a study run in parts (job arrays: `vbi study
// --part k/N`, reruns with `--indices`), exactly those of the unsplit run: every part's samples
// are collected by global index and the outputs are written from them alone. Refuses folders of
// another plan or another vbi version (the plan hash and version in each manifest.json), and
// reports the samples no folder holds, so that only those need to run again.
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>

#include "commands.hpp"
#include "phase_progress.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/version.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/folder_lock.hpp"
#include "vbi/io/history_store.hpp"
#include "vbi/io/run_limits.hpp"
#include "vbi/io/study_folder.hpp"
#include "vbi/io/study_runner.hpp"
#include "vbi/io/journal.hpp"

namespace vbi::app {
namespace {

/// Every finished sample's kept history must be in some folder intact (its checksum holds): the
/// merged folder gathers them as they are. Refused before --out is touched, naming the file.
void check_kept_histories(const std::vector<std::string>& folders,
                          const CollectedSamples& samples) {
  const KeptHistories kept = kept_histories(folders, samples.table.n_samples());
  for (std::size_t i = 0; i < kept.intact.size(); ++i) {
    if (kept.intact[i] || samples.table.status(i) != SampleStatus::ok) continue;
    const auto damaged = kept.damaged.find(i);
    const std::string why =
        damaged != kept.damaged.end()
            ? damaged->second
            : "the kept history of sample " + std::to_string(i) + " is in no folder's histories/" +
                  (kept.unreadable.empty() ? "" : " (" + kept.unreadable.front() + ")");
    throw InputError("vbi merge", "sample " + std::to_string(i),
                     why + ": continue its folder with vbi study --resume (the sample runs "
                           "again), then merge");
  }
}

}  // namespace

int merge_command(const CommandLine& cl) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  for (const std::string& folder : cl.folders)
    if (!fs::is_directory(folder))
      throw InputError("vbi merge", folder, "is not a folder (a study folder to merge)");
  // The plan, from the first folder's keys; every folder must hold the same plan and version.
  const Config config = read_keys_file(cl.folders.front());
  const StudyInput input = read_study(config, cl.limits.max_memory_bytes);
  check_study_fits(cl.limits, input, cl.threads);
  const Study study = make_study(input);
  check_study_results_fit(cl.limits, study, input);
  const std::string plan_json = ensemble_plan_json(config);
  const std::string hash = plan_hash(plan_json);
  std::error_code ec;
  for (const std::string& folder : cl.folders) {
    check_plan_file(folder, plan_json, "vbi merge");
    const ManifestIdentity id = read_manifest_identity(folder);
    if (!id.found)
      throw InputError("vbi merge", folder,
                       "holds no manifest.json: its run did not finish (continue it with "
                       "vbi study --resume)");
    if (id.version != version_string)
      throw InputError("vbi merge", folder,
                       "was written by vbi " + id.version + ", this is vbi " + version_string +
                           ": rerun it with this version");
    if (id.plan_hash != hash)
      throw InputError("vbi merge", folder,
                       "has plan hash " + id.plan_hash + ", the first folder " + hash +
                           ": another plan");
    if (fs::exists(cl.out_dir, ec) && fs::equivalent(folder, cl.out_dir, ec))
      throw InputError("--out", cl.out_dir, "is one of the folders to merge: choose another");
  }

  PhaseProgress phases("merge");
  const CollectedSamples samples = collect_samples(cl.folders, study, false, true, std::ref(phases));
  for (const std::string& problem : samples.problems) std::cerr << "vbi merge: " << problem << "\n";
  if (study.plan().keep_histories && history_options(input, 1).format == HistoryFormat::hdf5)
    check_kept_histories(cl.folders, samples);
  std::vector<std::size_t> all(study.plan().n_samples());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  StudyManifest m;
  m.plan_hash = hash;
  m.study_seed = study.plan().seed;
  m.road_seed = input.parameters.road.iso.seed;
  m.n_samples_planned = all.size();
  m.n_threads = cl.threads;
  m.hosts = {host_name()};
  m.merged_from = cl.folders;
  count_samples(samples, all, m);

  // An older study (a merge's outputs too) in --out is replaced only with --overwrite.
  check_new_study_folder(cl.out_dir, "vbi merge", cl.overwrite);
  create_folder(cl.out_dir);
  const FolderLock lock(cl.out_dir);
  check_new_study_folder(cl.out_dir, "vbi merge", cl.overwrite);  // under the lock
  remove_study_files(cl.out_dir);
  if (!m.missing.empty()) {
    // No outputs: they would not be the study's. The list, for the rerun.
    const std::string ranges = index_ranges(m.missing);
    write_file_atomically((fs::path(cl.out_dir) / "missing_indices.txt").string(), ranges + "\n");
    throw NumericalError(
        std::to_string(m.missing.size()) + " of " + std::to_string(all.size()) +
        " samples are in none of the folders" +
        (samples.n_damaged > 0 ? " intact (damaged records: above)" : "") + " (" + cl.out_dir +
        "/missing_indices.txt); run them with the study's keys (" + cl.folders.front() +
        "/keys.json) and --indices " + (ranges.size() > 200 ? "$(cat " + cl.out_dir +
        "/missing_indices.txt)" : ranges) + " --out NEW_FOLDER, then merge NEW_FOLDER too");
  }
  write_plan_files(cl.out_dir, plan_json, config);
  // The answer the study exists to give, on stdout (the progress and the file list: stderr).
  std::cout << write_outputs(cl.out_dir, study, input, samples, cl.threads, std::ref(phases))
                   .answer_markdown
            << std::flush;
  const std::size_t n_history_files = gather_histories(cl.folders, cl.out_dir);
  m.cpu_time_s = process_cpu_seconds() - cpu_start;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically((fs::path(cl.out_dir) / "manifest.json").string(), manifest_json(m));
  std::cerr << "vbi merge: " << m.n_done << " samples (" << m.n_failed << " failed) from "
            << cl.folders.size() << " folders";
  if (samples.n_duplicates > 0) std::cerr << ", " << samples.n_duplicates << " found twice";
  std::cerr << "; wrote " << (fs::path(cl.out_dir) / "samples.csv").string()
            << ", samples.units.json, spectra.csv, power.csv, summary.json, answer.md, answer.csv, manifest.json";
  if (n_history_files > 0) std::cerr << " and " << n_history_files << " history files";
  std::cerr << "\n";
  if (!m.failed.empty())
    std::cerr << "vbi merge: failed samples (see samples.csv, message): --indices "
              << index_ranges(m.failed) << "\n";
  return 0;
}

}  // namespace vbi::app
