// The command line's one convention (README): every mistake is one line
// "tooluse: error: ..." on stderr and exit status 1; --help and --version
// print and exit 0.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

using testing::run_tooluse;

void expect_error(const std::string& args, const std::string& message) {
  SCOPED_TRACE(args);
  auto r = run_tooluse(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tooluse: error: " + message + "\n");
  EXPECT_EQ(r.out, "");
}

TEST(Main, ParseMistakesAreOneLineAndExitOne) {
  expect_error("run --condition H1 --iterations 10 --out x",
               "--seed is required (tooluse run --help lists the options)");
  expect_error("run --condition H1 --iterations abc --seed 1 --out x",
               "Could not convert: --iterations = abc (tooluse run --help lists the options)");
  expect_error("", "A subcommand is required (tooluse --help lists the options)");
  expect_error("bogus", "unknown command 'bogus' (known: execute, run, render, sweep, report, "
                        "conditions)");
  expect_error("report", "dir is required (tooluse report --help lists the options)");
}

TEST(Main, HelpAndVersionExitZero) {
  auto v = run_tooluse("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out, "tooluse " TOOLUSE_VERSION "\n");
  auto h = run_tooluse("run --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--condition"), std::string::npos);
  EXPECT_EQ(h.err, "");
}

// Standard output behind a redirection to a full disk: the lines buffered
// at exit were lost and the exit status was 0. /dev/full fails every write
// with ENOSPC.
TEST(Main, AFullStandardOutputIsAnErrorNotAnExitZero) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const char* args : {"--version", "run --help", "conditions"}) {
    SCOPED_TRACE(args);
    auto r = testing::run_tooluse_into(args, "/dev/full");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "tooluse: error: cannot write to standard output: No space left on device\n");
  }
}

}  // namespace
}  // namespace tooluse::apps
