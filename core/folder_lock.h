#pragma once
// An exclusive lock on a folder, held while a process writes into it, so
// that two processes never work in one run folder at once (a cluster task
// resubmitted while the first still runs, two sweeps on one folder).
//
// It is an open-file-description lock (fcntl F_OFD_SETLK) on the file
// `<folder>/.lock`, opened for writing: unlike flock(2) on the folder, that
// kind of lock also holds across NFS clients, which is where cluster tasks
// run. The lock goes with the process however it ends (kill -9 included);
// the file stays until remove() (a finished run removes it).
#include <filesystem>
#include <string>

namespace tooluse::core {

class FolderLock {
 public:
  static constexpr const char* kFileName = ".lock";

  // Locks `folder` (which must exist) or throws InputError if another
  // process holds it; `guess` says in that message what the other process
  // probably is. Where the file system has no locks at all, it goes on
  // unlocked and says so on stderr: locking is a safeguard, not a condition.
  explicit FolderLock(const std::filesystem::path& folder,
                      const std::string& guess = "the same trial started twice?");
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  // Whether `folder` holds nothing but a lock file a killed process left:
  // an empty regular file named .lock, as this class creates it (a .lock
  // with something in it, or a folder of that name, is someone else's).
  static bool holds_only_a_lock_file(const std::filesystem::path& folder);

  bool held() const { return held_; }
  // Deletes the lock file, then lets the lock go (the folder's work is done).
  void remove();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace tooluse::core
