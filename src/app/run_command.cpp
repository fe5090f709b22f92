// `vbi run`: one crossing -> history.csv, extremes.csv and run.json in --out (default out/run),
// written atomically, run.json last, so a failed run leaves no half-written file; a study's folder
// is refused. The crossing itself is io/run_outputs (shared with
// the Python module).
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/folder_lock.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_limits.hpp"
#include "vbi/io/run_outputs.hpp"
#include "vbi/io/study_folder.hpp"

namespace vbi::app {

int run_crossing_command(const CommandLine& cl) {
  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  // Everything is computed before anything is written (a bad signal name must not leave a
  // history.csv behind).
  const RunOutputs run = with_key_locations(config, [&] {
    return run_outputs(config,
                       [&cl](const Scenario& scenario) { check_run_fits(cl.limits, scenario); });
  });

  // A study's folder is not a run's: its journal and outputs stay as they are.
  const FolderContents held = folder_contents(cl.out_dir);
  if (held.study)
    throw InputError("--out", cl.out_dir,
                     study_description(held) +
                         "; vbi run does not write into a study's folder: choose another --out");
  std::error_code ec;
  std::filesystem::create_directories(cl.out_dir, ec);
  if (ec) throw InputError("--out", cl.out_dir, "cannot create the output folder: " + ec.message());
  // One writer a folder, as a study's: two runs into one --out cannot leave one's run.json beside
  // the other's history, and a folder a study is writing refuses the run. Checked again under the
  // lock: a study may have started in it since.
  const FolderLock lock(cl.out_dir);
  if (folder_contents(cl.out_dir).study)
    throw InputError("--out", cl.out_dir,
                     study_description(folder_contents(cl.out_dir)) +
                         "; vbi run does not write into a study's folder: choose another --out");
  const std::filesystem::path out(cl.out_dir);
  // All or nothing: the files appear together (run.json last), and a psd.csv of an older
  // run is not left beside this run's history.
  OutputFiles files;
  files.add_csv((out / "history.csv").string(), run.result.history);
  if (run.has_psd) files.add_csv((out / "psd.csv").string(), run.psd);
  files.add_text((out / "extremes.csv").string(), extremes_csv(run.extremes));
  files.add_text((out / "run.json").string(), run.manifest);
  files.commit();
  if (!run.has_psd) std::filesystem::remove(out / "psd.csv", ec);
  std::cerr << "vbi run: " << run.result.n_steps << " steps to t = " << run.result.end_time
            << " s in " << run.wall_time_s * 1e3 << " ms; wrote " << (out / "history.csv").string()
            << ", extremes.csv, run.json\n";
  return 0;
}

}  // namespace vbi::app
