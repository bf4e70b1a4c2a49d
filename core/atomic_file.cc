#include "core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.h"

namespace tooluse::core {

void AtomicFile::Buffer::record() {
  if (first_errno_ == 0) first_errno_ = errno != 0 ? errno : EIO;
}

AtomicFile::Buffer::int_type AtomicFile::Buffer::overflow(int_type c) {
  const int_type r = std::filebuf::overflow(c);
  if (traits_type::eq_int_type(r, traits_type::eof())) record();  // its write(2) failed
  return r;
}

std::streamsize AtomicFile::Buffer::xsputn(const char* s, std::streamsize n) {
  const std::streamsize written = std::filebuf::xsputn(s, n);
  if (written < n) record();
  return written;
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp-" + std::to_string(::getpid())) {
  if (!buffer_.open(tmp_, std::ios::out | std::ios::binary | std::ios::trunc)) {
    throw InputError("cannot write '" + path_.string() + "': " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    buffer_.close();
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
  }
}

void AtomicFile::fail() const {
  const int e = buffer_.first_errno();
  throw InputError("cannot write '" + path_.string() + "': " +
                   (e != 0 ? std::strerror(e) : "write error"));
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_ || buffer_.first_errno() != 0) fail();
  if (!buffer_.close()) {
    buffer_.record();  // the last flush's, or close(2)'s
    fail();
  }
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
