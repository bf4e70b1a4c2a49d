#pragma once
// A file that appears whole or not at all: written to "<path>.tmp-<pid>",
// renamed onto <path> by commit(). Destroyed without commit() (an error was
// thrown on the way), the temporary is removed and <path> is untouched.
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

namespace tooluse::core {

class AtomicFile {
 public:
  // Opens the temporary; throws InputError naming the path if it cannot.
  explicit AtomicFile(std::filesystem::path path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream() { return out_; }
  // Flushes, checks the stream and renames into place; throws on failure.
  void commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temporary_path() const { return tmp_; }

 private:
  // A file buffer that keeps the errno of its first failed write, so that
  // whatever a writer does after it (formatting a number allocates) cannot
  // change the reason commit() gives: "No space left on device".
  class Buffer : public std::filebuf {
   public:
    int first_errno() const { return first_errno_; }
    void record();

   protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;

   private:
    int first_errno_ = 0;
  };
  [[noreturn]] void fail() const;

  std::filesystem::path path_;
  std::filesystem::path tmp_;
  Buffer buffer_;
  std::ostream out_{&buffer_};
  bool committed_ = false;
};

// Writes `contents` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace tooluse::core
