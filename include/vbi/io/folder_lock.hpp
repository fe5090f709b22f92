#pragma once
/// \file
/// One writer per output folder: an exclusive flock(2) on `<folder>/.vbi.lock`, held for the
/// object's life (and released by the kernel if the process dies), so that two processes on one
/// --out cannot interleave their journals or mix a run's files with another's. Taking it removes
/// the temporaries (`*.partial.<pid>.<n>`) that a killed writer left in the folder and its
/// subfolders: every writer of a folder holds its lock, so under it they are stale.
///
/// A writer that fails (the lock released while an exception unwinds: a refused resume, a full
/// disk) removes the lock file if it created it, so that a refusal leaves the folder as it found
/// it. It removes it while still holding the lock, and a writer takes the lock only on the file
/// the path still names, so that two writers never hold locks on two files of one path.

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
  std::string path_;
  int fd_ = -1;
  bool created_ = false;         ///< this object created the lock file
  int uncaught_at_start_ = 0;    ///< std::uncaught_exceptions() when the lock was taken
};

}  // namespace vbi
