#pragma once
// Test helper: runs the built `tooluse` binary through the shell and captures
// its exit code, stdout and stderr, as a user at a terminal would see them.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace tooluse::apps::testing {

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
  return r;
}

}  // namespace tooluse::apps::testing
