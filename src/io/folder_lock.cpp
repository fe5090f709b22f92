#include "vbi/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

FolderLock::FolderLock(const std::string& folder) {
  const std::string path = folder + "/.vbi.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError("--out", folder,
                     std::string("cannot create its lock file: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError("--out", folder,
                     error == EWOULDBLOCK
                         ? "another vbi is writing to this folder (it holds .vbi.lock)"
                         : std::string("cannot lock the folder: ") + std::strerror(error));
  }
  remove_leftover_partials(folder);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace vbi
