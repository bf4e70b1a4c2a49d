#include "core/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace tooluse::core {

FolderLock::FolderLock(const std::filesystem::path& folder) {
  fd_ = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    throw InputError("cannot open the folder '" + folder.string() + "': " + std::strerror(errno));
  }
  if (flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  close(fd_);
  fd_ = -1;
  if (error == EWOULDBLOCK) {
    throw InputError("'" + folder.string() +
                     "' is in use by another tooluse process (the same trial started twice?); "
                     "wait until it ends, then run this again to resume");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace tooluse::core
