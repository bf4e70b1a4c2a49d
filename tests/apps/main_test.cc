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
  expect_error("bogus", "unknown command 'bogus' (known: execute, run, render, sweep, evaluate, "
                        "report, conditions)");
  expect_error("report", "dir is required (tooluse report --help lists the options)");
}

// An unknown option is named first, with the nearest known option of the
// same command, even when a required option is missing too (CLI11 checks
// the required ones before it reports what it did not expect).
TEST(Main, AnUnknownOptionIsNamedWithTheNearestKnownOne) {
  expect_error("run --conditon H1 --iterations 10 --seed 1 --out x",
               "unknown option '--conditon' (did you mean '--condition'?) (tooluse run --help "
               "lists the options)");
  expect_error("run --conditon=H1 --iterations 10 --seed 1 --out x",
               "unknown option '--conditon' (did you mean '--condition'?) (tooluse run --help "
               "lists the options)");
  expect_error("run --condition H1 --iterations 10 --sede 1 --out x --resmue",
               "unknown option '--sede' (did you mean '--seed'?) (tooluse run --help lists the "
               "options)");
  expect_error("sweep --conditions H1 --trails 2 --iterations 10 --out x",
               "unknown option '--trails' (did you mean '--trials'?) (tooluse sweep --help lists "
               "the options)");
  // The options of the command given: --trials is sweep's, not run's.
  expect_error("run --condition H1 --iterations 10 --seed 1 --out x --trials 2",
               "unknown option '--trials' (tooluse run --help lists the options)");
  expect_error("execute --finalstate",
               "unknown option '--finalstate' (did you mean "
               "'--final-state'?) (tooluse execute --help lists the options)");
  expect_error("render --step rest --ouput x.png",
               "unknown option '--ouput' (did you mean '--output'?) (tooluse render --help lists "
               "the options)");
  expect_error("run --frobnicate",
               "unknown option '--frobnicate' (tooluse run --help lists the "
               "options)");
  expect_error("run -x", "unknown option '-x' (tooluse run --help lists the options)");
  expect_error("--verison",
               "unknown option '--verison' (did you mean '--version'?) (tooluse --help "
               "lists the options)");
  // Positional arguments and values that begin with '-' are not options.
  expect_error("report /nonexistent/sweep --outt y",
               "unknown option '--outt' (did you mean '--out'?) (tooluse report --help lists the "
               "options)");
  expect_error("sweep --conditions H1 --iterations 10 --seed-base -1 --out x",
               "--seed-base: a seed is an integer in 0..18446744073709551615, got '-1' (tooluse "
               "sweep --help lists the options)");
  auto conditions = run_tooluse("conditions");
  EXPECT_EQ(conditions.exit_code, 0) << conditions.err;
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
