#pragma once
// An exclusive lock on a folder, held while a process writes into it, so
// that two processes never work in one run folder at once (a cluster task
// resubmitted while the first still runs, two sweeps on one folder). It is
// flock(2) on the folder itself: no lock file is left behind, and the lock
// goes with the process however it ends (kill -9 included).
#include <filesystem>

namespace tooluse::core {

class FolderLock {
 public:
  // Locks `folder` (which must exist) or throws InputError if another
  // process holds it. Where the file system has no locks (some network
  // mounts), it goes on unlocked: locking is a safeguard, not a condition.
  explicit FolderLock(const std::filesystem::path& folder);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace tooluse::core
