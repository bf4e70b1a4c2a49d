#pragma once
// Test helper for the readers of architecture and condition files: writes
// a file and returns the message its reader throws, without the file's path
// ("12: module[2].name: two modules are named 'a'"), so that a test states
// the line, the key and the words.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"

namespace tooluse::learning::testing {

inline std::string write_file(const std::string& name, const std::string& text) {
  // Per process: CTest runs a file's tests in parallel processes.
  const std::string path =
      ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  return path;
}

// "no error" when `read` accepts it; "(no file:line) ..." when the message
// does not start with the file's path.
inline std::string error_of(const std::string& name, const std::string& text,
                            const std::function<void(const std::string&)>& read) {
  const std::string path = write_file(name, text);
  try {
    read(path);
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    const std::string prefix = path + ":";
    return m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : "(no file:line) " + m;
  }
  return "no error";
}

}  // namespace tooluse::learning::testing
