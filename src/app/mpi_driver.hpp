#pragma once
// `mpirun -n N vbi study`: the study's global indices handed out across MPI ranks in chunks, on
// request (dynamic load balancing: samples differ in cost, and a rank that finishes early asks
// again). Rank 0 serves the requests on its main thread (the only thread that calls MPI, so
// MPI_THREAD_FUNNELED is enough) while its own share of the samples runs on a second thread; every
// other rank runs its chunks and asks for the next. The ranks share nothing else: each writes its
// own store in the common --out folder (io/study_store), and rank 0 writes the outputs from all
// of them once every rank has finished. The results depend only on the plan and the global
// indices, so they are the same for any number of ranks and threads.
//
// The MPI calls themselves are in the module libvbi_mpi.so (app/mpi_module.h), loaded by the
// constructor: vbi does not link MPI, so a process that no MPI launcher started never loads it.
// Without MPI at build time (VBI_HAVE_MPI undefined) or without the module, only
// launched_size() works: a run under mpirun with more than one rank is refused.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

struct vbi_mpi_api;

namespace vbi::app {

/// What a rank reports at the end (manifest.json).
struct RankReport {
  std::string host;
  double cpu_time_s = 0.0;
  double n_samples = 0.0;  ///< run by this rank in this session
};

class MpiDriver {
 public:
  /// The number of ranks an MPI launcher started this process among (its environment: Open MPI,
  /// PMI, PMIx, Slurm's srun --mpi), 0 when it was not started by one.
  static int launched_size();
  /// Whether MPI support was built in and its module loads.
  static bool available();

  MpiDriver();  ///< loads the module, MPI_Init_thread (funneled)
  ~MpiDriver();  ///< MPI_Finalize
  MpiDriver(const MpiDriver&) = delete;
  MpiDriver& operator=(const MpiDriver&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Rank 0's `ok` and message to every rank (rank 0's setup either worked or every rank stops).
  void broadcast(bool& ok, std::string& message) const;
  /// Rank 0's `values` to every rank.
  void broadcast(std::vector<std::size_t>& values) const;

  /// Rank 0: runs `work(next)` on a second thread, `next` handing out chunks of `todo` of
  /// `own_chunk` indices, while this thread hands out chunks to the other ranks on request; once
  /// `stop` is set no more chunks are handed out. `progress(n)` is told of every n samples
  /// finished (on either thread). Returns when `work` has returned and every other rank has said
  /// it is done; rethrows an exception of `work`.
  void coordinate(const std::vector<std::size_t>& todo, std::size_t own_chunk,
                  const std::atomic<bool>& stop,
                  const std::function<void(const std::function<std::vector<std::size_t>()>&)>& work,
                  const std::function<void(std::size_t)>& progress) const;
  /// Other ranks: the next chunk of `todo` from rank 0 (empty: no more), after `finished`
  /// samples of the previous one.
  std::vector<std::size_t> request(const std::vector<std::size_t>& todo, std::size_t chunk,
                                   std::size_t finished) const;
  /// Other ranks: tells rank 0 this rank runs no more chunks (always, once, at the end).
  void done(std::size_t finished) const;

  /// Every rank's report, on rank 0 (empty on the others).
  std::vector<RankReport> gather(const RankReport& mine) const;
  void barrier() const;
  /// Ends every rank (a failure on one rank must not leave the others waiting).
  [[noreturn]] void abort(int status) const;

 private:
  /// Throws a vbi::NumericalError naming the call when `status` is not MPI_SUCCESS.
  void check(int status, const char* call) const;

  const vbi_mpi_api* mpi_ = nullptr;  ///< the module's table (app/mpi_module.h)
  int rank_ = 0, size_ = 1;
};

}  // namespace vbi::app
