#include "mpi_driver.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>

#include <dlfcn.h>
#include <unistd.h>

#include <stdexcept>

#include "mpi_module.h"
#include "vbi/core/error.hpp"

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

/// The folder of the running executable (/proc/self/exe), with a trailing '/'.
std::string executable_folder() {
  std::string path(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (n <= 0) return "./";
  path.resize(static_cast<std::size_t>(n));
  return path.substr(0, path.rfind('/') + 1);
}

/// The module's table, loaded once: VBI_MPI_MODULE if set, else libvbi_mpi.so next to vbi (the
/// build tree), else the installed one. RTLD_GLOBAL: Open MPI's own plug-ins resolve libmpi's
/// symbols from the global scope. `error` is set when nothing loads.
const vbi_mpi_api* load_module(std::string& error) {
  static std::string load_error;
  static const vbi_mpi_api* api = [] () -> const vbi_mpi_api* {
    std::vector<std::string> candidates;
    if (const char* forced = std::getenv("VBI_MPI_MODULE"); forced && *forced)
      candidates.emplace_back(forced);
    else
      candidates = {executable_folder() + "libvbi_mpi.so",
                    executable_folder() + VBI_MPI_MODULE_INSTALLED};
    for (const std::string& path : candidates) {
      if (::access(path.c_str(), F_OK) != 0) continue;
      void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
      if (!handle) {
        load_error = ::dlerror();
        return nullptr;
      }
      const auto entry = reinterpret_cast<vbi_mpi_module_entry>(::dlsym(handle, VBI_MPI_MODULE_ENTRY));
      const vbi_mpi_api* table = entry ? entry() : nullptr;
      if (!table || table->abi != VBI_MPI_MODULE_ABI) {
        load_error = path + " is not the MPI module of this vbi (rebuild it)";
        return nullptr;
      }
      return table;
    }
    load_error = "the MPI module was not found at " + candidates.front() +
                 (candidates.size() > 1 ? " or " + candidates.back() : std::string());
    return nullptr;
  }();
  error = load_error;
  return api;
}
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

bool MpiDriver::available() {
  std::string error;
  return load_module(error) != nullptr;
}

MpiDriver::MpiDriver() {
  std::string error;
  mpi_ = load_module(error);
  if (!mpi_) throw InputError("mpirun", std::to_string(launched_size()), error);
  check(mpi_->init(&rank_, &size_), "MPI_Init_thread");
}

MpiDriver::~MpiDriver() { mpi_->finalize(); }

void MpiDriver::check(int status, const char* call) const {
  if (status != 0)
    throw std::runtime_error(std::string(call) + " failed on rank " + std::to_string(rank_) +
                             " (MPI error " + std::to_string(status) + ")");
}

void MpiDriver::broadcast(bool& ok, std::string& message) const {
  std::uint64_t header[2] = {ok ? 1u : 0u, message.size()};
  check(mpi_->broadcast(header, 2, vbi_mpi_uint64), "MPI_Bcast");
  ok = header[0] == 1;
  message.resize(header[1]);
  if (header[1] > 0)
    check(mpi_->broadcast(message.data(), static_cast<int>(header[1]), vbi_mpi_char), "MPI_Bcast");
}

void MpiDriver::broadcast(std::vector<std::size_t>& values) const {
  std::uint64_t n = values.size();
  check(mpi_->broadcast(&n, 1, vbi_mpi_uint64), "MPI_Bcast");
  std::vector<std::uint64_t> buffer(values.begin(), values.end());
  buffer.resize(n);
  // In pieces below 2^31 elements (MPI counts are int).
  for (std::uint64_t begin = 0; begin < n; begin += 1u << 30) {
    const std::uint64_t count = std::min<std::uint64_t>(n - begin, 1u << 30);
    check(mpi_->broadcast(buffer.data() + begin, static_cast<int>(count), vbi_mpi_uint64),
          "MPI_Bcast");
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
    int flag = 0, source = 0;
    check(mpi_->probe_any(tag_request, &flag, &source), "MPI_Iprobe");
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    Request r{};
    check(mpi_->receive(&r, 2, vbi_mpi_uint64, source, tag_request), "MPI_Recv");
    if (r.finished > 0) progress(r.finished);
    if (r.chunk == 0) {
      --running;
      continue;
    }
    // A failed work thread on rank 0 hands out nothing more: the other ranks finish too.
    const auto range = failed.load() ? std::pair<std::uint64_t, std::uint64_t>{0, 0} : take(r.chunk);
    const std::uint64_t reply[2] = {range.first, range.second};
    check(mpi_->send(reply, 2, vbi_mpi_uint64, source, tag_chunk), "MPI_Send");
  }
  worker.join();
  if (failure) std::rethrow_exception(failure);
}

std::vector<std::size_t> MpiDriver::request(const std::vector<std::size_t>& todo,
                                            std::size_t chunk, std::size_t finished) const {
  const Request r{std::max<std::uint64_t>(chunk, 1), finished};
  check(mpi_->send(&r, 2, vbi_mpi_uint64, 0, tag_request), "MPI_Send");
  std::uint64_t range[2] = {0, 0};
  check(mpi_->receive(range, 2, vbi_mpi_uint64, 0, tag_chunk), "MPI_Recv");
  return std::vector<std::size_t>(todo.begin() + static_cast<long>(range[0]),
                                  todo.begin() + static_cast<long>(range[1]));
}

void MpiDriver::done(std::size_t finished) const {
  const Request r{0, finished};
  check(mpi_->send(&r, 2, vbi_mpi_uint64, 0, tag_request), "MPI_Send");
}

std::vector<RankReport> MpiDriver::gather(const RankReport& mine) const {
  char host[256] = {};
  std::strncpy(host, mine.host.c_str(), sizeof host - 1);
  const double numbers[2] = {mine.cpu_time_s, mine.n_samples};
  std::vector<char> hosts(rank_ == 0 ? 256 * static_cast<std::size_t>(size_) : 0);
  std::vector<double> all(rank_ == 0 ? 2 * static_cast<std::size_t>(size_) : 0);
  check(mpi_->gather(host, hosts.data(), 256, vbi_mpi_char), "MPI_Gather");
  check(mpi_->gather(numbers, all.data(), 2, vbi_mpi_double), "MPI_Gather");
  std::vector<RankReport> reports;
  if (rank_ != 0) return reports;
  for (int r = 0; r < size_; ++r)
    reports.push_back({std::string(hosts.data() + 256 * r), all[2 * r], all[2 * r + 1]});
  return reports;
}

void MpiDriver::barrier() const { check(mpi_->barrier(), "MPI_Barrier"); }

void MpiDriver::abort(int status) const {
  mpi_->abort_all(status);
  std::exit(status);
}

#else  // without MPI

bool MpiDriver::available() { return false; }
MpiDriver::MpiDriver() {
  throw InputError("mpirun", std::to_string(launched_size()),
                   "this vbi was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiDriver::~MpiDriver() = default;
void MpiDriver::check(int, const char*) const {}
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
