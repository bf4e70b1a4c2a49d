#pragma once
// The file of an --output option (`execute --output`, `render --output`),
// written whole or not at all (core/atomic_file.h), and only where it may
// be: a new file, or a file the command itself wrote before, which it
// replaces; a character device or a FIFO (/dev/null, a named pipe) is
// written into, as standard output would be, never replaced by a file.
// Anything else (a folder, a file the command did not write, a block
// device, a symbolic link to nothing, a file inside a run or report folder)
// is refused before anything is written. A symbolic link to a file the command wrote stays a link: the
// file it points to is replaced.
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "core/atomic_file.h"

namespace tooluse::core {

class OutputFile {
 public:
  // `ours(path)` tells whether the existing regular file at `path` is one
  // the command wrote, `ours_text` what such a file is for the message ("a
  // PNG written by tooluse render"); `option` names the option ("--output").
  // Throws InputError naming the file if it may not be written.
  OutputFile(const std::filesystem::path& path, const std::string& option,
             const std::function<bool(const std::filesystem::path&)>& ours,
             const std::string& ours_text);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  // Flushes and checks the stream, renames a file into place; throws
  // InputError naming the file on failure.
  void commit();

 private:
  std::filesystem::path path_;
  std::unique_ptr<AtomicFile> file_;  // a file: written beside, renamed onto it
  std::ofstream device_;              // a character device or a FIFO: written into
};

}  // namespace tooluse::core
