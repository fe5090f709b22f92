#include "vbi/io/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"

namespace vbi {
namespace {

/// The user's environment refused a write (disk full, permission, a missing folder): exit 2 like
/// bad input, naming the path and the system's reason.
[[noreturn]] void io_failure(const std::string& path, const std::string& what, int error) {
  throw InputError(path, "", what + ": " + std::strerror(error));
}

/// fsync of a file or folder opened with `flags`; the system's reason in an InputError.
void sync_opened(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    io_failure(path, "cannot sync it", error);
  }
  ::close(fd);
}

}  // namespace

void sync_file(const std::string& path) { sync_opened(path, O_RDONLY); }

void sync_folder_of(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  sync_opened(folder.empty() ? "." : folder, O_RDONLY | O_DIRECTORY);
}

namespace {

/// The path a write to `path` should reach: through every symbolic link to its target, so that a
/// link is written through and never replaced by a file of its own.
std::string through_links(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return p.string();
}

/// A file written under a name no other process or thread uses, fsynced, then renamed into place
/// and the folder fsynced, so a reader sees the old file or the whole new one, even after a crash.
/// On any failure the temporary is removed and the old file is left as it was. A symbolic link is
/// written through (its target is the file replaced); a device or a FIFO (/dev/stdout, a pipe)
/// is written directly, never renamed over: only a regular file the program writes is replaced.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path) : path_(path) {
    // What the path is, links followed by the kernel (/dev/stdout -> /proc/self/fd/1 -> a pipe).
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
      open_directly(path, status);
      return;
    }
    path_ = through_links(path);  // a regular file (or none yet): replaced where it lives
    static std::atomic<unsigned long> counter{0};
    temporary_ = path + ".partial." + std::to_string(::getpid()) + "." +
                 std::to_string(counter.fetch_add(1));
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd_ < 0) io_failure(path_, "cannot create " + temporary_, errno);
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !direct_) ::unlink(temporary_.c_str());
  }

  void write(const char* data, std::size_t n) {
    while (n > 0) {
      const ssize_t written = ::write(fd_, data, n);
      if (written < 0) {
        if (errno == EINTR) continue;
        io_failure(path_, "cannot write " + temporary_, errno);
      }
      data += written;
      n -= static_cast<std::size_t>(written);
    }
  }

  void commit() {
    finish();
    rename();
  }

  /// Everything on disk under the temporary name.
  void finish() {
    if (direct_) {  // a device or a pipe: nothing to sync (fsync fails with EINVAL there)
      if (::close(fd_) != 0) {
        fd_ = -1;
        io_failure(path_, "cannot close it", errno);
      }
      fd_ = -1;
      return;
    }
    if (::fsync(fd_) != 0) io_failure(path_, "cannot write " + temporary_ + " to disk", errno);
    if (::close(fd_) != 0) {
      fd_ = -1;
      io_failure(path_, "cannot close " + temporary_, errno);
    }
    fd_ = -1;
  }

  /// The temporary renamed into place, and the folder synced.
  void rename() {
    if (direct_) {
      committed_ = true;
      return;
    }
    if (::rename(temporary_.c_str(), path_.c_str()) != 0)
      io_failure(path_, "cannot rename " + temporary_ + " into place", errno);
    committed_ = true;
    sync_folder_of(path_);  // the rename itself is durable once the folder is synced
  }

 private:
  // A path that exists and is not a regular file: written in place, or refused.
  void open_directly(const std::string& given, const std::filesystem::file_status& status) {
    namespace fs = std::filesystem;
    if (fs::is_directory(status)) io_failure(given, "is a folder, not a file to write", EISDIR);
    direct_ = true;
    temporary_ = path_;  // the messages name the path itself
    // A FIFO without a reader would block the open forever: refuse it instead.
    const bool fifo = fs::is_fifo(status);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | (fifo ? O_NONBLOCK : 0));
    if (fd_ < 0)
      io_failure(given, errno == ENXIO ? "is a FIFO no process reads" : "cannot open it", errno);
    if (fifo) ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
  }

  std::string path_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
  bool direct_ = false;  ///< a device or FIFO, written in place
};

/// CSV text of `table`, streamed into `file` through a fixed buffer: a long history is never
/// held twice in memory.
void stream_csv(const HistoryTable& table, AtomicFile& file) {
  std::string buffer;
  constexpr std::size_t flush_at = 1 << 20;
  buffer.reserve(flush_at + 4096);
  for (std::size_t j = 0; j < table.n_columns(); ++j) {
    if (j) buffer += ',';
    buffer += table.columns()[j];
  }
  buffer += '\n';
  char number[max_shortest_length];
  for (std::size_t i = 0; i < table.n_rows(); ++i) {
    for (std::size_t j = 0; j < table.n_columns(); ++j) {
      if (j) buffer += ',';
      buffer.append(number, write_shortest(number, table(i, j)));
    }
    buffer += '\n';
    if (buffer.size() >= flush_at) {
      file.write(buffer.data(), buffer.size());
      buffer.clear();
    }
  }
  file.write(buffer.data(), buffer.size());
}

}  // namespace

struct OutputFiles::Pending {
  std::vector<std::unique_ptr<AtomicFile>> files;
};

OutputFiles::OutputFiles() : pending_(std::make_unique<Pending>()) {}
OutputFiles::~OutputFiles() = default;

void OutputFiles::add_text(const std::string& path, const std::string& text) {
  auto file = std::make_unique<AtomicFile>(path);
  file->write(text.data(), text.size());
  file->finish();
  pending_->files.push_back(std::move(file));
}

void OutputFiles::add_csv(const std::string& path, const HistoryTable& table) {
  auto file = std::make_unique<AtomicFile>(path);
  stream_csv(table, *file);
  file->finish();
  pending_->files.push_back(std::move(file));
}

void OutputFiles::add_streamed(
    const std::string& path,
    const std::function<void(const std::function<void(const std::string&)>&)>& produce) {
  auto file = std::make_unique<AtomicFile>(path);
  std::string buffer;
  constexpr std::size_t flush_at = 1 << 20;
  produce([&](const std::string& text) {
    buffer += text;
    if (buffer.size() >= flush_at) {
      file->write(buffer.data(), buffer.size());
      buffer.clear();
    }
  });
  file->write(buffer.data(), buffer.size());
  file->finish();
  pending_->files.push_back(std::move(file));
}

void OutputFiles::commit() {
  for (auto& file : pending_->files) file->rename();
  pending_->files.clear();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.write(text.data(), text.size());
  file.commit();
}

void write_csv(const HistoryTable& table, const std::string& path) {
  AtomicFile file(path);
  stream_csv(table, file);
  file.commit();
}

}  // namespace vbi
