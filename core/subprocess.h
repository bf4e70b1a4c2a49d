#pragma once
// Runs another program and captures what it prints: used to submit cluster
// jobs (sbatch) and to run the report, where the caller must see both the
// output and the exit status. No shell is involved: arguments are passed as
// they are, so paths with spaces or quotes need no escaping.
#include <string>
#include <vector>

namespace tooluse::core {

struct ProcessResult {
  int exit_code = -1;  // the exit status, or 128 + signal if it was killed
  std::string out;
  std::string err;
};

// Runs `args[0]` (looked up in PATH if it has no '/') with `args`, stdin from
// /dev/null. Throws InputError if it cannot be started (not found, not
// executable): the message names the program.
ProcessResult run_process(const std::vector<std::string>& args);

// The absolute path of `program` in PATH, or "" if it is not there.
std::string find_in_path(const std::string& program);

}  // namespace tooluse::core
