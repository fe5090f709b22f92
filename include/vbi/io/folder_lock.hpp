#pragma once
/// \file
/// One writer per output folder: an exclusive flock(2) on `<folder>/.vbi.lock`, held for the
/// object's life (and released by the kernel if the process dies), so that two processes on one
/// --out cannot interleave their journals or mix a run's files with another's. Taking it removes
/// the temporaries (`*.partial.<pid>.<n>`) that a killed writer left in the folder and its
/// subfolders: every writer of a folder holds its lock, so under it they are stale.

#include <string>

namespace vbi {

class FolderLock {
 public:
  /// Takes the lock or throws InputError("--out", folder, "another vbi is writing ...").
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace vbi
