#include "mpi_driver.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>

#include "vbi/core/error.hpp"

#ifdef VBI_HAVE_MPI
#include <mpi.h>
#endif

namespace vbi::app {
namespace {

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : 0;
}

#ifdef VBI_HAVE_MPI
constexpr int tag_request = 1, tag_chunk = 2;

/// A rank's message to rank 0: [chunk wanted (0: done), samples finished since the last one].
struct Request {
  std::uint64_t chunk, finished;
};
#endif

}  // namespace

int MpiDriver::launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (const int n = env_int(name); n > 0) return n;
  // Open MPI's mpirun also sets PMIX_RANK without a size; Slurm's srun with --mpi sets PMI_*.
  if (std::getenv("OMPI_COMM_WORLD_RANK") || std::getenv("PMIX_RANK")) return 1;
  return 0;
}

#ifdef VBI_HAVE_MPI

bool MpiDriver::available() { return true; }

MpiDriver::MpiDriver() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiDriver::~MpiDriver() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void MpiDriver::broadcast(bool& ok, std::string& message) const {
  std::uint64_t header[2] = {ok ? 1u : 0u, message.size()};
  MPI_Bcast(header, 2, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  ok = header[0] == 1;
  message.resize(header[1]);
  if (header[1] > 0) MPI_Bcast(message.data(), static_cast<int>(header[1]), MPI_CHAR, 0, MPI_COMM_WORLD);
}

void MpiDriver::broadcast(std::vector<std::size_t>& values) const {
  std::uint64_t n = values.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  std::vector<std::uint64_t> buffer(values.begin(), values.end());
  buffer.resize(n);
  // In pieces below 2^31 elements (MPI counts are int).
  for (std::uint64_t begin = 0; begin < n; begin += 1u << 30) {
    const std::uint64_t count = std::min<std::uint64_t>(n - begin, 1u << 30);
    MPI_Bcast(buffer.data() + begin, static_cast<int>(count), MPI_UINT64_T, 0, MPI_COMM_WORLD);
  }
  values.assign(buffer.begin(), buffer.end());
}

void MpiDriver::coordinate(
    const std::vector<std::size_t>& todo, std::size_t own_chunk, const std::atomic<bool>& stop,
    const std::function<void(const std::function<std::vector<std::size_t>()>&)>& work,
    const std::function<void(std::size_t)>& progress) const {
  std::mutex mutex;  // guards `next`, shared by this thread and the work thread
  std::size_t next = 0;
  const auto take = [&](std::size_t chunk) {
    std::lock_guard<std::mutex> lock(mutex);
    const std::size_t begin = stop.load() ? todo.size() : next;
    const std::size_t end = std::min(todo.size(), begin + chunk);
    next = std::max(next, end);
    return std::pair<std::uint64_t, std::uint64_t>{begin, end};
  };
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::thread worker([&] {
    try {
      work([&] {
        const auto [begin, end] = take(own_chunk);
        return std::vector<std::size_t>(todo.begin() + static_cast<long>(begin),
                                        todo.begin() + static_cast<long>(end));
      });
    } catch (...) {
      failure = std::current_exception();
      failed.store(true);
    }
  });
  // Serve the other ranks. Polled, with a short sleep when nothing is waiting: a blocking
  // MPI_Recv spins in Open MPI and would take a core from the work thread.
  int running = size_ - 1;
  while (running > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_request, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    Request r{};
    MPI_Recv(&r, 2, MPI_UINT64_T, status.MPI_SOURCE, tag_request, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (r.finished > 0) progress(r.finished);
    if (r.chunk == 0) {
      --running;
      continue;
    }
    // A failed work thread on rank 0 hands out nothing more: the other ranks finish too.
    const auto range = failed.load() ? std::pair<std::uint64_t, std::uint64_t>{0, 0} : take(r.chunk);
    const std::uint64_t reply[2] = {range.first, range.second};
    MPI_Send(reply, 2, MPI_UINT64_T, status.MPI_SOURCE, tag_chunk, MPI_COMM_WORLD);
  }
  worker.join();
  if (failure) std::rethrow_exception(failure);
}

std::vector<std::size_t> MpiDriver::request(const std::vector<std::size_t>& todo,
                                            std::size_t chunk, std::size_t finished) const {
  const Request r{std::max<std::uint64_t>(chunk, 1), finished};
  MPI_Send(&r, 2, MPI_UINT64_T, 0, tag_request, MPI_COMM_WORLD);
  std::uint64_t range[2] = {0, 0};
  MPI_Recv(range, 2, MPI_UINT64_T, 0, tag_chunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return std::vector<std::size_t>(todo.begin() + static_cast<long>(range[0]),
                                  todo.begin() + static_cast<long>(range[1]));
}

void MpiDriver::done(std::size_t finished) const {
  const Request r{0, finished};
  MPI_Send(&r, 2, MPI_UINT64_T, 0, tag_request, MPI_COMM_WORLD);
}

std::vector<RankReport> MpiDriver::gather(const RankReport& mine) const {
  char host[256] = {};
  std::strncpy(host, mine.host.c_str(), sizeof host - 1);
  const double numbers[2] = {mine.cpu_time_s, mine.n_samples};
  std::vector<char> hosts(rank_ == 0 ? 256 * static_cast<std::size_t>(size_) : 0);
  std::vector<double> all(rank_ == 0 ? 2 * static_cast<std::size_t>(size_) : 0);
  MPI_Gather(host, 256, MPI_CHAR, hosts.data(), 256, MPI_CHAR, 0, MPI_COMM_WORLD);
  MPI_Gather(numbers, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::vector<RankReport> reports;
  if (rank_ != 0) return reports;
  for (int r = 0; r < size_; ++r)
    reports.push_back({std::string(hosts.data() + 256 * r), all[2 * r], all[2 * r + 1]});
  return reports;
}

void MpiDriver::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

void MpiDriver::abort(int status) const {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

#else  // without MPI

bool MpiDriver::available() { return false; }
MpiDriver::MpiDriver() {
  throw InputError("mpirun", std::to_string(launched_size()),
                   "this vbi was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiDriver::~MpiDriver() = default;
void MpiDriver::broadcast(bool&, std::string&) const {}
void MpiDriver::broadcast(std::vector<std::size_t>&) const {}
void MpiDriver::coordinate(
    const std::vector<std::size_t>&, std::size_t, const std::atomic<bool>&,
    const std::function<void(const std::function<std::vector<std::size_t>()>&)>&,
    const std::function<void(std::size_t)>&) const {}
std::vector<std::size_t> MpiDriver::request(const std::vector<std::size_t>&, std::size_t,
                                            std::size_t) const {
  return {};
}
void MpiDriver::done(std::size_t) const {}
std::vector<RankReport> MpiDriver::gather(const RankReport&) const { return {}; }
void MpiDriver::barrier() const {}
void MpiDriver::abort(int status) const { std::exit(status); }

#endif

}  // namespace vbi::app
