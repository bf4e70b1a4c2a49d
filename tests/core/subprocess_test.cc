#include "core/subprocess.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace tooluse::core {
namespace {

TEST(RunProcess, CapturesOutputErrorAndExitStatus) {
  const ProcessResult r =
      run_process({"sh", "-c", "printf 'out line\\n'; printf 'err line\\n' >&2; exit 3"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "out line\n");
  EXPECT_EQ(r.err, "err line\n");
}

TEST(RunProcess, PassesArgumentsWithoutAShell) {
  const ProcessResult r = run_process({"printf", "%s|", "a b", "it's", "$HOME"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "a b|it's|$HOME|");
}

TEST(RunProcess, ReadsLargeOutputOnBothStreamsWithoutBlocking) {
  // More than a pipe holds (64 KiB) on each stream at once.
  const ProcessResult r = run_process(
      {"sh", "-c", "head -c 300000 /dev/zero; head -c 200000 /dev/zero >&2"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.size(), 300000u);
  EXPECT_EQ(r.err.size(), 200000u);
}

TEST(RunProcess, ReportsASignalAs128PlusItsNumber) {
  EXPECT_EQ(run_process({"sh", "-c", "kill -9 $$"}).exit_code, 128 + 9);
}

TEST(RunProcess, AMissingProgramIsAnInputErrorNamingIt) {
  try {
    run_process({"tooluse-no-such-program", "x"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "'tooluse-no-such-program' is not found in PATH or is not executable");
  }
  EXPECT_THROW(run_process({"/nonexistent/prog"}), InputError);
}

TEST(FindInPath, FindsProgramsAndNotFolders) {
  EXPECT_EQ(find_in_path("sh").empty(), false);
  EXPECT_EQ(find_in_path("tooluse-no-such-program"), "");
  EXPECT_EQ(find_in_path("/bin/sh"), "/bin/sh");
}

}  // namespace
}  // namespace tooluse::core
