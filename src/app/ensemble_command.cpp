// `vbi ensemble`: the Monte Carlo plan run in parallel, journaled between chunks so that an
// interruption (Ctrl-C, kill) loses at most one chunk and `--resume` continues where it stopped.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "commands.hpp"
#include "run_limits.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/folder_lock.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/study_parameters.hpp"

namespace vbi::app {
namespace {

// The one mutable global of the program: a signal handler can reach nothing else. Lock-free, so
// setting it from the handler is async-signal-safe.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt(int) { interrupted.store(true); }

/// Progress on stderr: a bar with rate and ETA on a terminal, a plain line every 10 % otherwise.
class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done)
      : total_(total),
        done_(already_done),
        start_done_(already_done),
        tty_(isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}
  void advance(std::size_t n) {
    done_ += n;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_ - start_done_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    const int percent =
        static_cast<int>(100.0 * static_cast<double>(done_) / static_cast<double>(total_));
    if (tty_) {
      const int width = 30, filled = percent * width / 100;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu %3d%%  %.0f samples/s  ETA %.0f s ",
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                   done_, total_, percent, rate, eta);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else if (percent / 10 > last_decile_ || done_ == total_) {
      last_decile_ = percent / 10;
      std::fprintf(stderr, "vbi ensemble: %zu/%zu samples (%d %%), %.0f samples/s, ETA %.0f s\n",
                   done_, total_, percent, rate, eta);
    }
    std::fflush(stderr);
  }

 private:
  std::size_t total_, done_, start_done_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

int ensemble_command(const CommandLine& cl) {
  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  const StudyInput input = read_study(config);
  const StudyPlan& plan = input.plan;
  check_study_fits(cl, input);
  const Study ensemble = make_study(input);
  const std::string plan_json = ensemble_plan_json(config);
  const std::filesystem::path out(cl.out_dir);

  std::vector<SampleResult> results;
  std::unique_ptr<FolderLock> lock;  // one writer per folder, for the whole run
  // The results are kept until the summary (the PSD quantiles need every spectrum): refuse a
  // plan whose results alone would not fit, before any crossing runs.
  check_study_results_fit(cl, ensemble, input);
  const JournalShape shape{plan.n_samples(), plan.signals.size(), plan.indicators.size(),
                           plan.draws.size(), ensemble.frequency_grid().size()};
  if (cl.resume) {
    if (!std::filesystem::is_directory(out))
      throw InputError("--resume", cl.out_dir, "holds no plan.json: nothing to resume");
    lock = std::make_unique<FolderLock>(cl.out_dir);
    results = read_journal(cl.out_dir, plan_json, shape);
  } else {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec)
      throw InputError("--out", cl.out_dir, "cannot create the output folder: " + ec.message());
    lock = std::make_unique<FolderLock>(cl.out_dir);
    // A new ensemble: nothing of an older one stays to be mixed with it (every input has been
    // checked by now, so a refused plan leaves the folder as it was).
    for (const auto& entry : std::filesystem::directory_iterator(out, ec)) {
      const std::string name = entry.path().filename().string();
      const bool output = name == "journal.jsonl" || name == "samples.csv" ||
                          name == "samples.units.json" || name == "spectra.csv" ||
                          name == "power.csv" || name == "summary.json" || name == "histories" ||
                          (name.rfind("psd_", 0) == 0 && entry.path().extension() == ".csv");
      if (output) std::filesystem::remove_all(entry.path(), ec);
    }
    write_file_atomically((out / "plan.json").string(), plan_json);
  }
  std::set<std::size_t> done;
  for (const auto& r : results) done.insert(r.index);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.n_samples(); ++i)
    if (!done.count(i)) todo.push_back(i);

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  Progress progress(plan.n_samples(), done.size());
  const auto start = std::chrono::steady_clock::now();
  if (!todo.empty())
    std::cerr << "vbi ensemble: " << todo.size() << " of " << plan.n_samples() << " samples to run"
              << (cl.resume ? " (resumed)" : "") << "\n";
  ensemble.run(
      todo, cl.threads,
      [&](std::vector<SampleResult>& chunk) {
        append_journal(cl.out_dir, chunk);
        if (plan.keep_histories) {
          std::filesystem::create_directories(out / "histories");
          for (const SampleResult& r : chunk) {
            HistoryTable history({}, 0);
            ensemble.run_sample(r.index, &history);
            if (history.n_rows() > 0)
              write_csv(
                  history,
                  (out / "histories" / ("sample_" + std::to_string(r.index) + ".csv")).string());
          }
        }
        for (auto& r : chunk) results.push_back(std::move(r));
        progress.advance(chunk.size());
      },
      interrupted);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  std::sort(results.begin(), results.end(),
            [](const SampleResult& a, const SampleResult& b) { return a.index < b.index; });
  write_ensemble_outputs(cl.out_dir, ensemble, input, results, wall, cl.threads);
  std::size_t failed = 0;
  for (const auto& r : results) failed += r.status == SampleStatus::ok ? 0 : 1;
  if (interrupted.load()) {
    std::cerr << "\nvbi ensemble: interrupted; " << results.size() << " of " << plan.n_samples()
              << " samples done and written to " << cl.out_dir << "; continue with --resume\n";
    return 130;
  }
  if (!results.empty() && failed == results.size())
    throw NumericalError("every sample failed (outputs written to " + cl.out_dir +
                         "); the first: " + results.front().message);
  std::cerr << "vbi ensemble: " << results.size() << " samples (" << failed << " failed) in "
            << wall << " s (" << (wall > 0 ? static_cast<double>(todo.size()) / wall : 0.0)
            << " samples/s); wrote " << (out / "samples.csv").string()
            << ", samples.units.json, spectra.csv, power.csv, summary.json\n";
  return 0;
}

}  // namespace vbi::app
