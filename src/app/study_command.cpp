// `vbi study` (old name `vbi ensemble`): the Monte Carlo plan run in parallel (OpenMP threads, and
// MPI ranks under mpirun: app/mpi_driver), every finished chunk stored (io/study_store: journal
// and HDF5 spectra) so that an interruption (Ctrl-C, kill) loses at most one chunk and `--resume`
// continues where it stopped. `--part k/N` and `--indices` run a deterministic subset of the
// global indices into a folder of its own, for `vbi merge`.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include "commands.hpp"
#include "mpi_driver.hpp"
#include "phase_progress.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/folder_lock.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/run_limits.hpp"
#include "vbi/io/study_parameters.hpp"
#include "vbi/io/study_folder.hpp"
#include "vbi/io/study_runner.hpp"
#include "vbi/io/study_store.hpp"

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
      std::fprintf(stderr, "vbi study: %zu/%zu samples (%d %%), %.0f samples/s, ETA %.0f s\n",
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

/// The global indices `cl` selects: all, the part k/N (index mod N = k - 1), or a list.
std::vector<std::size_t> selected_indices(const CommandLine& cl, std::size_t n_samples) {
  std::vector<std::size_t> selected;
  if (!cl.indices.empty()) {
    std::vector<bool> chosen(n_samples, false);
    const std::string& text = cl.indices;
    const std::string what = "must be global sample indices below " + std::to_string(n_samples) +
                             " as a comma list of i or i-j (e.g. 0-99,250)";
    std::size_t begin = 0;
    while (begin <= text.size()) {
      const std::size_t end = std::min(text.find(',', begin), text.size());
      const std::string item = text.substr(begin, end - begin);
      const std::size_t dash = item.find('-');
      long first = 0, last = 0;
      try {
        first = parse_integer("--indices", item.substr(0, dash));
        last =
            dash == std::string::npos ? first : parse_integer("--indices", item.substr(dash + 1));
      } catch (const InputError&) {
        throw InputError("--indices", text, what);
      }
      if (first < 0 || last < first || static_cast<std::size_t>(last) >= n_samples)
        throw InputError("--indices", text, what);
      for (long i = first; i <= last; ++i) chosen[static_cast<std::size_t>(i)] = true;
      begin = end + 1;
    }
    for (std::size_t i = 0; i < n_samples; ++i)
      if (chosen[i]) selected.push_back(i);
    return selected;
  }
  const std::size_t n = cl.n_parts > 0 ? static_cast<std::size_t>(cl.n_parts) : 1;
  const std::size_t k = cl.n_parts > 0 ? static_cast<std::size_t>(cl.part - 1) : 0;
  for (std::size_t i = k; i < n_samples; i += n) selected.push_back(i);
  return selected;
}

std::string selection_text(const CommandLine& cl) {
  if (!cl.indices.empty()) return "indices " + cl.indices;
  if (cl.n_parts > 0) return "part " + std::to_string(cl.part) + "/" + std::to_string(cl.n_parts);
  return "all";
}

}  // namespace

int study_command(const CommandLine& cl) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  // Under mpirun every rank runs this command; rank 0 prepares the folder and writes the outputs.
  std::unique_ptr<MpiDriver> mpi;
  if (MpiDriver::launched_size() > 1 || (MpiDriver::launched_size() == 1 && MpiDriver::available()))
    mpi = std::make_unique<MpiDriver>();
  const int rank = mpi ? mpi->rank() : 0, n_ranks = mpi ? mpi->size() : 1;

  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  const CheckedStudy checked(config, cl.limits, cl.threads);
  const StudyInput& input = checked.input;
  const Study& study = checked.study;
  const StudyPlan& plan = input.plan;
  const std::filesystem::path out(cl.out_dir);
  StudyFolderOptions options;
  options.folder = cl.out_dir;
  options.resume = cl.resume;
  options.overwrite = cl.overwrite;
  options.threads = cl.threads;
  options.selected = selected_indices(cl, plan.n_samples());
  options.selection = selection_text(cl);
  options.start = start;
  const std::size_t n_selected = options.selected.size();

  std::mutex progress_mutex;
  std::optional<Progress> progress;
  const auto advance = [&](std::size_t n) {
    std::lock_guard<std::mutex> guard(progress_mutex);
    progress->advance(n);
  };
  const auto announce = [&](std::size_t to_run, std::size_t already_done) {
    progress.emplace(n_selected, already_done);
    if (rank == 0 && to_run > 0)
      std::cerr << "vbi study: " << to_run << " of " << n_selected << " samples to run"
                << (cl.resume ? " (resumed)" : "")
                << (n_ranks > 1 ? " on " + std::to_string(n_ranks) + " ranks" : "") << "\n";
  };
  // Ctrl-C (and SIGTERM) while the samples run: the chunk being run is finished and stored, the
  // outputs of what is done are written, and the exit status is 130.
  struct Handlers {
    void install() {
      std::signal(SIGINT, on_interrupt);
      std::signal(SIGTERM, on_interrupt);
    }
    ~Handlers() {
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
    }
  } handlers;

  PhaseProgress phases("study");  // the phases after the crossings, when they take long
  StudyFolderReport report;
  double n_run_all = 0.0;  // every rank's samples of this session
  if (!mpi || n_ranks == 1) {
    // One process: the library's driver (io/study_runner), the same as vbi.study(out=...).
    StudyFolderHooks hooks;
    hooks.note = [](const std::string& line) { std::cerr << "vbi study: " << line << "\n"; };
    hooks.started = [&](std::size_t to_run, std::size_t, std::size_t already_done) {
      announce(to_run, already_done);
      handlers.install();
    };
    hooks.chunk_stored = advance;
    hooks.output_phases = std::ref(phases);
    hooks.finished_running = [] {
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
    };
    report = run_study_folder(options, config, input, study, interrupted, hooks);
    n_run_all = static_cast<double>(report.n_run);
  } else {
    const auto on_every_rank = [&](auto&& step) {
      // A failure on one rank ends all of them (the others would wait for it forever); rank 0
      // says why, the others are quiet.
      try {
        return step();
      } catch (const SpecError& e) {
        std::cerr << "vbi: error (rank " << rank << "): " << with_key(e).what() << "\n";
        mpi->abort(2);
      } catch (const InputError& e) {
        std::cerr << "vbi: error (rank " << rank << "): " << e.what() << "\n";
        mpi->abort(2);
      } catch (const std::exception& e) {
        std::cerr << "vbi: error (rank " << rank << "): " << e.what() << "\n";
        mpi->abort(1);
      }
    };
    const std::string plan_json = ensemble_plan_json(config);
    // Rank 0: the folder (locked for the whole run), what is done already, what is left to run.
    PreparedStudyFolder prepared;
    bool ready = true;
    std::string failure;
    if (rank == 0) {
      try {
        prepared = prepare_study_folder(options, config, plan_json, study, input, [](const std::string& l) {
          std::cerr << "vbi study: " << l << "\n";
        });
      } catch (const std::exception& e) {
        ready = false;
        failure = e.what();
      }
    }
    mpi->broadcast(ready, failure);
    if (!ready) {
      if (rank == 0) std::cerr << "vbi: error: " << failure << "\n";
      return 2;
    }
    mpi->broadcast(prepared.todo);
    announce(prepared.todo.size(), prepared.already_done);
    handlers.install();
    std::size_t n_run = 0;
    const auto run_start = std::chrono::steady_clock::now();
    on_every_rank([&] {
      const std::unique_ptr<StudyStoreWriter> store = make_study_store(
          cl.out_dir, rank == 0 ? "main" : "rank" + std::to_string(rank), study, input,
          cl.threads);
      std::size_t finished = 0;  // since the last request
      const auto on_chunk = [&](std::vector<SampleResult>& chunk) {
        store->append(chunk);  // spectra, kept histories, then the journal lines
        n_run += chunk.size();
        if (rank == 0)
          advance(chunk.size());
        else
          finished += chunk.size();
      };
      const std::size_t chunk = Study::chunk_size(cl.threads);
      const std::vector<std::size_t>& todo = prepared.todo;
      if (rank == 0) {
        mpi->coordinate(
            todo, chunk, interrupted,
            [&](const Study::NextIndices& next) {
              study.run(next, cl.threads, on_chunk, interrupted);
            },
            advance);
      } else {
        study.run(
            [&] {
              const std::size_t n = finished;
              finished = 0;
              return mpi->request(todo, chunk, n);
            },
            cl.threads, on_chunk, interrupted);
        mpi->done(finished);
      }
    });
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const double run_wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

    // Every rank's report; then rank 0 alone writes the outputs from every store in the folder.
    const RankReport mine{host_name(), process_cpu_seconds() - cpu_start,
                          static_cast<double>(n_run)};
    const std::vector<RankReport> reports = mpi->gather(mine);
    if (rank != 0) return interrupted.load() ? 130 : 0;
    StudyFolderWriters writers;
    writers.n_ranks = n_ranks;
    for (const RankReport& r : reports) {
      n_run_all += r.n_samples;
      writers.hosts.push_back(r.host);
      writers.cpu_time_s += r.cpu_time_s;
    }
    report = finish_study_folder(options, study, input, plan_json, writers, interrupted.load(),
                                 std::ref(phases));
    report.run_wall_s = run_wall;
  }
  const StudyManifest& m = report.manifest;
  // The answer the study exists to give, on stdout (the progress and the file list: stderr).
  if (report.wrote_outputs) std::cout << report.texts.answer_markdown << std::flush;

  if (interrupted.load()) {
    std::cerr << "\nvbi study: interrupted; " << m.n_done << " of " << n_selected
              << " samples done and written to " << cl.out_dir << "; continue with --resume\n";
    return 130;
  }
  check_some_sample_ok(report, cl.out_dir);
  // The rate of the samples run (the summary and the files after them are in the total).
  const double run_wall = report.run_wall_s;
  std::cerr << "vbi study: " << m.n_done << " samples (" << m.n_failed << " failed) in " << run_wall
            << " s (" << (run_wall > 0 ? n_run_all / run_wall : 0.0) << " samples/s), "
            << m.wall_time_s << " s with the outputs; wrote ";
  if (report.wrote_outputs)
    std::cerr << (out / "samples.csv").string()
              << ", samples.units.json, spectra.csv, power.csv, summary.json, answer.md, answer.csv, manifest.json\n";
  else
    std::cerr << (out / "manifest.json").string() << " and the part's stores (" << m.selection
              << "); join the parts with vbi merge --out DIR FOLDER...\n";
  if (!m.failed.empty())
    std::cerr << "vbi study: failed samples (see samples.csv, message): --indices "
              << index_ranges(m.failed) << "\n";
  return 0;
}

}  // namespace vbi::app
