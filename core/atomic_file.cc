#include "core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.h"

namespace tooluse::core {

namespace {
std::string reason() { return errno ? std::strerror(errno) : "write error"; }
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp-" + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw InputError("cannot write '" + path_.string() + "': " + std::strerror(errno));
  }
  errno = 0;
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
  }
}

void AtomicFile::commit() {
  // errno is the failed write's (a full disk: "No space left on device"):
  // a failed stream does no more system calls, and the writers stop at
  // their first failed write and come here (`tooluse execute`, which
  // computes between its writes, returns at once: apps/execute_command.cc).
  out_.flush();
  if (!out_) throw InputError("cannot write '" + path_.string() + "': " + reason());
  out_.close();
  if (!out_) throw InputError("cannot write '" + path_.string() + "': " + reason());
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw InputError("cannot rename onto '" + path_.string() + "': " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  AtomicFile file(path);
  file.stream() << contents;
  file.commit();
}

}  // namespace tooluse::core
