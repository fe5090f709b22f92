#pragma once
/// \file
/// What `vbi study`, `vbi merge` and the Python module's vbi.study(out=...) share: what an output
/// folder holds, preparing it (the old outputs of another plan removed first), the plan's files in
/// it, and writing the outputs from the stores of one or more folders (docs/interface.md, "Files").
/// io/study_runner.hpp runs a study into a folder with these.
#include <string>
#include <vector>

#include "vbi/analysis/study.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/study_manifest.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/io/study_store.hpp"

namespace vbi {

/// What an output folder already holds (nothing is created or changed to find out).
struct FolderContents {
  bool study = false;       ///< plan.json, keys.json or a journal: a study's (or a merge's)
  bool run = false;         ///< run.json or history.csv: the outputs of `vbi run`
  std::size_t n_journal_lines = 0;  ///< the samples its journals hold (finished or failed)
  std::string study_files;  ///< the study files found, e.g. "plan.json, keys.json, journal.jsonl"
  std::string run_files;    ///< the run files found, e.g. "run.json, history.csv"
};
FolderContents folder_contents(const std::string& folder);
/// "holds a study (plan.json, journal.jsonl: 8 samples done)", for a refusal.
std::string study_description(const FolderContents& c);
/// Refuses (InputError naming --out and the folder) an output folder of `command` ("vbi study",
/// "vbi merge") that holds a study, unless `overwrite`, or a run's outputs; before anything is
/// created in it, so that a refusal leaves every byte as it was.
void check_new_study_folder(const std::string& folder, const std::string& command, bool overwrite);

/// Creates `folder` (InputError naming --out if it cannot be).
void create_folder(const std::string& folder);
/// Removes every study output and store of `folder` (a new study starts there).
void remove_study_files(const std::string& folder);
/// Writes plan.json and keys.json (the keys as given: vbi merge rebuilds the plan from them).
void write_plan_files(const std::string& folder, const std::string& plan_json,
                      const Config& config);
/// Writes keys.json alone.
void write_keys_file(const std::string& folder, const Config& config);
/// The keys a folder's keys.json holds (InputError naming the folder if it has none).
Config read_keys_file(const std::string& folder);
/// Whether the folder's keys.json reads and gives the plan `plan_json` (false for a missing,
/// damaged or edited one).
bool keys_file_gives_plan(const std::string& folder, const std::string& plan_json);

/// The samples done, ok, failed and missing (of `selected`) in `samples`, into `m`.
void count_samples(const CollectedSamples& samples, const std::vector<std::size_t>& selected,
                   StudyManifest& m);

/// Writes the outputs (samples.csv, samples.units.json, spectra.csv, power.csv, summary.json,
/// answer.md, answer.csv) of the collected samples into `folder`; returns summary.json's and
/// answer.md's text (the commands print the answer on stdout). `progress` hears of the phases
/// that take long (app/phase_progress.hpp on the command line).
StudyOutputTexts write_outputs(const std::string& folder, const Study& study,
                               const StudyInput& input, const CollectedSamples& samples,
                               int n_threads, const ProgressCallback& progress = {});

/// The host name, and this process's CPU time so far [s] (every thread).
std::string host_name();
double process_cpu_seconds();

}  // namespace vbi
