#include "core/folder_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace tooluse::core {

FolderLock::FolderLock(const std::filesystem::path& folder, const std::string& guess)
    : path_(folder / kFileName) {
  fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError("cannot open the lock file '" + path_.string() + "': " +
                     std::strerror(errno));
  }
  struct flock lock = {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;  // the whole file
  if (fcntl(fd_, F_OFD_SETLK, &lock) == 0) {
    held_ = true;
    return;
  }
  const int error = errno;
  if (error == EAGAIN || error == EACCES) {
    close(fd_);
    fd_ = -1;
    throw InputError("'" + folder.string() + "' is in use by another tooluse process (" + guess +
                     "); wait until it ends, then run this again to resume");
  }
  std::fprintf(stderr,
               "tooluse: warning: cannot lock '%s' (%s): this file system has no locks; make "
               "sure no other process works in this folder\n",
               path_.c_str(), std::strerror(error));
}

bool FolderLock::holds_only_a_lock_file(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    std::error_code ignored;
    if (it->path().filename() != kFileName || it->is_symlink(ignored) ||
        !it->is_regular_file(ignored) || it->file_size(ignored) != 0) {
      return false;
    }
  }
  return !ec;  // a folder that cannot be listed is not taken for an empty one
}

void FolderLock::remove() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // first, so that no one locks the file we are leaving
  close(fd_);
  fd_ = -1;
  held_ = false;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace tooluse::core
