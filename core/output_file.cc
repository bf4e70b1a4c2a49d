#include "core/output_file.h"

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.h"
#include "core/output_folder.h"

namespace tooluse::core {

namespace fs = std::filesystem;

OutputFile::OutputFile(const fs::path& path, const std::string& option,
                       const std::function<bool(const fs::path&)>& ours,
                       const std::string& ours_text)
    : path_(path) {
  const std::string named = option + " '" + path.string() + "'";
  // A run's files are its own (its .checkpoint is removed whole when it
  // ends), and a report folder is replaced whole by the next report.
  refuse_inside_run_or_report(path, option);
  std::error_code ec;
  const fs::file_status target = fs::status(path, ec);  // through symbolic links
  if (!fs::exists(target)) {
    if (fs::is_symlink(fs::symlink_status(path, ec))) {
      throw InputError(named + " is a symbolic link to a missing file ('" +
                       fs::read_symlink(path, ec).string() + "'); give the file itself");
    }
    file_ = std::make_unique<AtomicFile>(path);
    return;
  }
  if (fs::is_directory(target)) {
    throw InputError(named + " is a folder; give the name of a file");
  }
  if (fs::is_regular_file(target)) {
    if (!ours(path)) {
      throw InputError(named + " exists and is not " + ours_text +
                       ", so it is not replaced: delete it yourself, or choose another " + option);
    }
    // The file a symbolic link points to, so that the link stays one.
    const fs::path file = fs::canonical(path, ec);
    file_ = std::make_unique<AtomicFile>(ec ? path : file);
    return;
  }
  if (fs::is_character_file(target) || fs::is_fifo(target)) {
    device_.open(path, std::ios::out | std::ios::binary);
    if (!device_) throw InputError("cannot write '" + path.string() + "': " + std::strerror(errno));
    return;
  }
  throw InputError(named + " is neither a file nor a character device nor a FIFO; it is not "
                   "written");
}

std::ostream& OutputFile::stream() { return file_ ? file_->stream() : device_; }

void OutputFile::commit() {
  if (file_) {
    file_->commit();
    return;
  }
  errno = 0;
  device_.flush();
  const int flushed = errno;
  if (!device_) {
    throw InputError("cannot write '" + path_.string() + "': " +
                     (flushed != 0 ? std::strerror(flushed) : "write error"));
  }
  device_.close();
}

}  // namespace tooluse::core
