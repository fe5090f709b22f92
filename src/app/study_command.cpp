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
#include <set>

#include "commands.hpp"
#include "mpi_driver.hpp"
#include "phase_progress.hpp"
#include "run_limits.hpp"
#include "study_folder.hpp"
#include "vbi/analysis/study.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/ensemble_output.hpp"
#include "vbi/io/files.hpp"
#include "vbi/io/folder_lock.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/study_parameters.hpp"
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
  const auto on_every_rank = [&](auto&& step) {
    // A failure on one rank ends all of them (the others would wait for it forever); rank 0 says
    // why, the others are quiet.
    if (!mpi || n_ranks == 1) return step();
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

  const Config config = Config::from_sources(cl.config_file, cl.overrides);
  const StudyInput input = read_study(config);
  const StudyPlan& plan = input.plan;
  check_study_fits(cl, input);
  const Study study = make_study(input);
  check_study_results_fit(cl, study, input);
  const std::string plan_json = ensemble_plan_json(config);
  const std::filesystem::path out(cl.out_dir);
  const std::vector<std::size_t> selected = selected_indices(cl, plan.n_samples());
  const bool whole = cl.indices.empty() && cl.n_parts == 0;

  // Rank 0: the folder (locked for the whole run), what is done already, what is left to run.
  std::unique_ptr<FolderLock> lock;
  std::vector<std::size_t> todo;
  std::size_t already_done = 0;
  bool ready = true;
  std::string failure;
  if (rank == 0) {
    try {
      if (cl.resume) {
        if (!std::filesystem::is_directory(out))
          throw InputError("--resume", cl.out_dir, "holds no plan.json: nothing to resume");
        // Checked before the lock is taken (a refused folder gets no .vbi.lock), and again under
        // it (another vbi may have replaced the study meanwhile).
        check_plan_file(cl.out_dir, plan_json, "--resume");
        lock = std::make_unique<FolderLock>(cl.out_dir);
        check_plan_file(cl.out_dir, plan_json, "--resume");
        const CollectedSamples done = collect_samples({cl.out_dir}, study, true);
        for (const std::string& problem : done.problems)
          std::cerr << "vbi study: " << problem << "; its samples run again\n";
        for (std::size_t i : selected)
          if (done.table.done(i))
            ++already_done;
          else
            todo.push_back(i);
      } else {
        // Finished work is never lost: a folder holding a study (or a run) is refused, before
        // anything is created in it, unless --overwrite replaces the study.
        check_new_study_folder(cl.out_dir, "vbi study", cl.overwrite);
        create_folder(cl.out_dir);
        lock = std::make_unique<FolderLock>(cl.out_dir);
        check_new_study_folder(cl.out_dir, "vbi study", cl.overwrite);  // under the lock
        // A new study: nothing of an older one stays to be mixed with it (every input has been
        // checked by now, so a refused plan leaves the folder as it was).
        remove_study_files(cl.out_dir);
        write_plan_files(cl.out_dir, plan_json, config);
        todo = selected;
      }
      todo = study.road_order(std::move(todo));  // the samples of one road close together
    } catch (const std::exception& e) {
      if (!mpi || n_ranks == 1) throw;
      ready = false;
      failure = e.what();
    }
  }
  if (mpi && n_ranks > 1) {
    mpi->broadcast(ready, failure);
    if (!ready) {
      if (rank == 0) std::cerr << "vbi: error: " << failure << "\n";
      return 2;
    }
    mpi->broadcast(todo);
  }

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  std::mutex progress_mutex;
  Progress progress(selected.size(), already_done);
  const auto advance = [&](std::size_t n) {
    std::lock_guard<std::mutex> guard(progress_mutex);
    progress.advance(n);
  };
  if (rank == 0 && !todo.empty())
    std::cerr << "vbi study: " << todo.size() << " of " << selected.size() << " samples to run"
              << (cl.resume ? " (resumed)" : "")
              << (n_ranks > 1 ? " on " + std::to_string(n_ranks) + " ranks" : "") << "\n";
  std::size_t n_run = 0;
  const auto run_start = std::chrono::steady_clock::now();
  on_every_rank([&] {
    StudyStoreWriter store(
        cl.out_dir, rank == 0 ? "main" : "rank" + std::to_string(rank), study,
        Study::chunk_size(cl.threads),
        HistoryOptions{input.parameters.ensemble_history_format == "csv" ? HistoryFormat::csv
                                                                         : HistoryFormat::hdf5,
                       input.parameters.ensemble_history_compression, cl.threads},
        input.parameters.ensemble_spectra_compression);
    std::size_t finished = 0;  // since the last request (MPI)
    const auto on_chunk = [&](std::vector<SampleResult>& chunk) {
      store.append(chunk);  // spectra, kept histories, then the journal lines (the chunk, and
                            // its histories, are dropped when Study::run takes the next one)
      n_run += chunk.size();
      if (!mpi || n_ranks == 1 || rank == 0)
        advance(chunk.size());
      else
        finished += chunk.size();
    };
    const std::size_t chunk = Study::chunk_size(cl.threads);
    if (!mpi || n_ranks == 1) {
      study.run(todo, cl.threads, on_chunk, interrupted);
    } else if (rank == 0) {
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
  RankReport mine{host_name(), process_cpu_seconds() - cpu_start, static_cast<double>(n_run)};
  std::vector<RankReport> reports{mine};
  if (mpi && n_ranks > 1) reports = mpi->gather(mine);
  if (rank != 0) return interrupted.load() ? 130 : 0;

  const double cpu_outputs = process_cpu_seconds();
  PhaseProgress phases("study");
  const CollectedSamples samples = collect_samples({cl.out_dir}, study, false, std::ref(phases));
  if (whole) write_outputs(cl.out_dir, study, input, samples, cl.threads, std::ref(phases));
  StudyManifest m;
  m.plan_hash = plan_hash(plan_json);
  m.selection = selection_text(cl);
  m.study_seed = plan.seed;
  m.road_seed = input.parameters.iso.seed;
  m.n_samples_planned = plan.n_samples();
  count_samples(samples, selected, m);
  m.n_ranks = n_ranks;
  m.n_threads = cl.threads;
  double n_run_all = 0.0;  // every rank's samples of this session
  for (const RankReport& r : reports) {
    n_run_all += r.n_samples;
    m.hosts.push_back(r.host);
    m.cpu_time_s += r.cpu_time_s;
  }
  m.cpu_time_s += process_cpu_seconds() - cpu_outputs;  // rank 0's summary
  m.interrupted = interrupted.load();
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically((out / "manifest.json").string(), manifest_json(m));

  if (interrupted.load()) {
    std::cerr << "\nvbi study: interrupted; " << m.n_done << " of " << selected.size()
              << " samples done and written to " << cl.out_dir << "; continue with --resume\n";
    return 130;
  }
  if (m.n_done > 0 && m.n_failed == m.n_done)
    throw NumericalError("every sample failed (outputs written to " + cl.out_dir +
                         "); the first: " + samples.table.result(m.failed.front()).message);
  // The rate of the samples run (the summary and the files after them are in the total).
  std::cerr << "vbi study: " << m.n_done << " samples (" << m.n_failed << " failed) in " << run_wall
            << " s (" << (run_wall > 0 ? n_run_all / run_wall : 0.0) << " samples/s), "
            << m.wall_time_s << " s with the outputs; wrote ";
  if (whole)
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
