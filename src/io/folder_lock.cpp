#include "vbi/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

// Whether `name` is a temporary of io/files' atomic writes: `<target>.partial.<pid>.<n>`.
bool is_partial_name(const std::string& name) {
  const std::size_t at = name.rfind(".partial.");
  if (at == std::string::npos || at == 0) return false;
  const std::string tail = name.substr(at + 9);  // <pid>.<n>
  const std::size_t dot = tail.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == tail.size()) return false;
  for (std::size_t i = 0; i < tail.size(); ++i)
    if (i != dot && (tail[i] < '0' || tail[i] > '9')) return false;
  return true;
}

// The temporaries a killed writer left in `folder` and its subfolders one level down (spectra/,
// histories/): under the lock no other vbi writes there, so every one of them is stale.
void remove_leftover_partials(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto sweep = [&](const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file(ec) && is_partial_name(entry.path().filename().string()))
        fs::remove(entry.path(), ec);
  };
  sweep(folder);
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_directory(ec) && !entry.is_symlink(ec)) sweep(entry.path());
}

}  // namespace

FolderLock::FolderLock(const std::string& folder)
    : path_(folder + "/.vbi.lock"), uncaught_at_start_(std::uncaught_exceptions()) {
  // A failing writer removes the lock file it created (under its lock): a file opened just before
  // that and locked just after is no longer the folder's, and is let go for the path's new one.
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    created_ = fd_ >= 0;
    if (!created_ && errno == EEXIST) fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
      const int error = errno;
      if (error == ENOENT && attempt < 100) continue;  // removed between the two opens
      throw InputError("--out", folder,
                       std::string("cannot create its lock file: ") + std::strerror(error));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      throw InputError("--out", folder,
                       error == EWOULDBLOCK
                           ? "another vbi is writing to this folder (it holds .vbi.lock)"
                           : std::string("cannot lock the folder: ") + std::strerror(error));
    }
    struct stat held {}, named {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino)
      break;
    ::close(fd_);
    fd_ = -1;
    if (attempt >= 100)
      throw InputError("--out", folder, "cannot lock the folder: its .vbi.lock keeps changing");
  }
  remove_leftover_partials(folder);
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  if (created_ && std::uncaught_exceptions() > uncaught_at_start_) ::unlink(path_.c_str());
  ::close(fd_);  // closing releases the lock
}

}  // namespace vbi
