#pragma once
// Test helper: runs the built `tooluse` binary through the shell and captures
// its exit code, stdout and stderr, as a user at a terminal would see them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/tree_snapshot.h"

namespace tooluse::apps::testing {

using tooluse::test_tree::tree_snapshot;

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every result file of the runs under `root` (their CSV tables and
// config.json; not provenance.json, which holds timings), by relative path.
inline std::map<std::string, std::string> result_files(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".csv" || e.path().filename() == "config.json")) {
      files[fs::relative(e.path(), root).string()] = slurp(e.path().string());
    }
  }
  return files;
}

// What a refusal must be: exit 1 and exactly one line on stderr,
// "tooluse: error: ..." holding `why`. Use as EXPECT_TRUE(refused(r, "...")).
inline ::testing::AssertionResult refused(const CliResult& r, const std::string& why) {
  const bool one_line = !r.err.empty() && r.err.find('\n') == r.err.size() - 1;
  if (r.exit_code == 1 && one_line && r.err.rfind("tooluse: error: ", 0) == 0 &&
      r.err.find(why) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "exit " << r.exit_code << ", stderr:\n"
                                       << r.err << "(expected one error line saying '" << why
                                       << "')";
}

// `args` is shell text appended to the binary path (quote what needs it).
inline CliResult run_tooluse(const std::string& args, const std::string& stdin_text = "") {
  static int counter = 0;
  const std::string base =
      ::testing::TempDir() + "/cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  std::ofstream(base + ".in") << stdin_text;
  const std::string cmd = std::string(TOOLUSE_BIN) + " " + args + " <" + base + ".in >" + base +
                          ".out 2>" + base + ".err";
  int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  for (const char* ext : {".in", ".out", ".err"}) std::filesystem::remove(base + ext);
  return r;
}

// The same, with standard output into `stdout_path` (a file, or a device
// such as /dev/full), not captured.
inline CliResult run_tooluse_into(const std::string& args, const std::string& stdout_path) {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "/cli_into_" + std::to_string(::getpid()) +
                           "_" + std::to_string(counter++);
  const std::string cmd =
      std::string(TOOLUSE_BIN) + " " + args + " </dev/null >" + stdout_path + " 2>" + base + ".err";
  int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(base + ".err");
  std::filesystem::remove(base + ".err");
  return r;
}

// Starts `tooluse args` in the background in its own process group, output
// to `log`, as the user `uid` if >= 0 (a root test dropping its rights);
// returns its pid (kill it with kill(-pid, SIGKILL)).
inline pid_t spawn_tooluse(const std::string& args, const std::string& log, int uid = -1) {
  pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (uid >= 0 && (setgid(static_cast<gid_t>(uid)) != 0 || setuid(static_cast<uid_t>(uid)) != 0)) {
      _exit(126);
    }
    const std::string cmd = "exec " + std::string(TOOLUSE_BIN) + " " + args + " >" + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

}  // namespace tooluse::apps::testing
