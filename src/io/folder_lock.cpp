#include "vbi/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vbi/core/error.hpp"

namespace vbi {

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
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace vbi
