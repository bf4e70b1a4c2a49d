// `tooluse execute` as a user runs it: the binary, its files and exit codes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

using testing::refused;
using testing::run_tooluse;
using testing::tree_snapshot;
namespace fs = std::filesystem;

const std::string kExamples = std::string(TOOLUSE_SOURCE_DIR) + "/assets/examples/movements.csv";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) v.push_back(std::stod(f));
  return v;
}

TEST(ExecuteCommand, ReproducesTheSpecReferenceVectorFromStdin) {
  auto r = run_tooluse("execute --profile cogsci2016",
                       "0.924197,-0.569363,-0.875116,-0.910702,0.439348,0.291507,-0.806210,"
                       "-0.388741,0.269785,-0.623245,-0.310115,-0.730651\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto v = numbers(lines(r.out).at(0));
  ASSERT_EQ(v.size(), 25u);
  EXPECT_NEAR(v[0], -0.78186590, 1e-8);
  EXPECT_NEAR(v[13], 1.17375506, 1e-8);
  EXPECT_EQ(v[23], 9);
  EXPECT_NEAR(v[24], 0.09466617, 1e-8);
}

TEST(ExecuteCommand, FinalStateAndHeader) {
  auto r = run_tooluse("execute --profile cogsci2016 --final-state --header --input " + kExamples);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto l = lines(r.out);
  ASSERT_EQ(l.size(), 5u) << "a header and one line per movement";
  EXPECT_EQ(l[0].rfind("hand_x_15,hand_x_32,hand_x_49,hand_y_15", 0), 0u) << l[0];
  EXPECT_NE(l[0].find(",held,box"), std::string::npos);
  auto v = numbers(l[2]);
  ASSERT_EQ(v.size(), 35u);
  EXPECT_EQ(v[33], 1) << "stick 1 held at the end";
  EXPECT_EQ(v[34], 9) << "box 9";
  EXPECT_EQ(v[31], v[21]) << "final sphere x, unclipped, equals the sensory value here";
}

// A motor CSV may begin with the motor columns' names, the header tooluse
// writes for them (samples.columns.txt; a DataFrame of tooluse.load_samples'
// motor columns written with to_csv(index=False)).
TEST(ExecuteCommand, AcceptsTheMotorHeaderAsTheFirstLine) {
  const std::string header = "m0,m1,m2,m3,m4,m5,m6,m7,m8,m9,m10,m11\n";
  const std::string moves = testing::slurp(kExamples);
  auto plain = run_tooluse("execute --final-state", moves);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  auto headed = run_tooluse("execute --final-state", header + moves);
  ASSERT_EQ(headed.exit_code, 0) << headed.err;
  EXPECT_EQ(headed.out, plain.out);
  auto twice = run_tooluse("execute", header + header + moves);
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_EQ(twice.err, "tooluse: error: <stdin>:2: value 1 'm0' is not a number\n");
  auto sensory = run_tooluse("execute", "hand_x_12,hand_x_25\n");
  EXPECT_EQ(sensory.exit_code, 1);
  EXPECT_EQ(sensory.err,
            "tooluse: error: <stdin>:1: value 1 'hand_x_12' is not a number (a first line of "
            "column names must be the motor header 'm0,m1,m2,m3,m4,m5,m6,m7,m8,m9,m10,m11')\n");
}

TEST(ExecuteCommand, SameInputSameBytesAcrossProcesses) {
  auto a = run_tooluse("execute --final-state --input " + kExamples);
  auto b = run_tooluse("execute --final-state --input " + kExamples);
  ASSERT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.out, b.out);
}

TEST(ExecuteCommand, OutputFileIsWrittenWholeOrNotAtAll) {
  fs::path dir = fs::path(::testing::TempDir()) / "execute_output";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::path out = dir / "s.csv";
  auto ok = run_tooluse("execute --input " + kExamples + " --output " + out.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out, "");
  EXPECT_EQ(lines(testing::slurp(out)).size(), 4u);

  fs::path bad_in = dir / "bad.csv";
  std::ofstream(bad_in) << "0,0,0,0,0,0,0,0,0,0,0,0\n0,0,0,0,0,nan,0,0,0,0,0,0\n";
  fs::path out2 = dir / "never.csv";
  auto bad = run_tooluse("execute --input " + bad_in.string() + " --output " + out2.string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err, "tooluse: error: " + bad_in.string() +
                         ":2: value 6 'nan' is not finite (NaN and infinity are not motor "
                         "values)\n");
  EXPECT_FALSE(fs::exists(out2)) << "no output file when the command fails";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2)
      << "no temporary left behind";
}

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("execute_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// --output replaces only what execute wrote: a user's file of that name is
// refused, one error line, and everything left as it was.
TEST(ExecuteCommand, OutputOntoAFileItDidNotWriteIsRefused) {
  const fs::path dir = fresh("users_file");
  std::ofstream(dir / "notes.txt") << "my notes\n";
  std::ofstream(dir / "table.csv") << "a,b\n1,2\n";
  std::ofstream(dir / "short.csv") << "0.1,0.2,0.3\n";  // numbers, but not 25 or 35 of them
  fs::create_symlink("missing.csv", dir / "dangling.csv");
  const auto before = tree_snapshot(dir);
  for (const char* name : {"notes.txt", "table.csv", "short.csv"}) {
    EXPECT_TRUE(refused(run_tooluse("execute --input " + kExamples + " --output " +
                                    (dir / name).string()),
                        "exists and is not a file written by tooluse execute"))
        << name;
  }
  EXPECT_TRUE(refused(run_tooluse("execute --input " + kExamples + " --output " +
                                  (dir / "dangling.csv").string()),
                      "is a symbolic link to a missing file"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

TEST(ExecuteCommand, OutputReplacesItsOwnFileThroughALinkThatStaysOne) {
  const fs::path dir = fresh("own_file");
  const fs::path out = dir / "out.csv";
  ASSERT_EQ(run_tooluse("execute --header --input " + kExamples + " --output " + out.string())
                .exit_code, 0);
  fs::create_symlink("out.csv", dir / "link.csv");
  auto r = run_tooluse("execute --final-state --input " + kExamples + " --output " +
                       (dir / "link.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(lines(testing::slurp(out)).size(), 4u) << "the header gone: replaced";
  EXPECT_EQ(numbers(lines(testing::slurp(out))[0]).size(), 35u);
  // Without the header, with 25 columns: its own as well.
  ASSERT_EQ(run_tooluse("execute --input " + kExamples + " --output " + out.string()).exit_code,
            0);
  EXPECT_EQ(numbers(lines(testing::slurp(out))[0]).size(), 25u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

// A FIFO (or a character device such as /dev/null) is written into as
// standard output would be; it was replaced by a regular file.
TEST(ExecuteCommand, OutputIntoAFifoIsWrittenIntoNotReplaced) {
  const fs::path dir = fresh("fifo");
  const fs::path fifo = dir / "out.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opened for reading first, without blocking, so that the command's open
  // for writing returns; its few lines fit in the pipe's buffer.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  auto r = run_tooluse("execute --input " + kExamples + " --output " + fifo.string());
  std::string got;
  char buffer[4096];
  for (ssize_t n; (n = ::read(reader, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
  ::close(reader);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(got, run_tooluse("execute --input " + kExamples).out);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// On standard output as with --output: a full disk is an error (exit 1,
// the reason), whether the output is a few lines (written at exit) or more
// than one of the command's 1 MiB chunks (written as it goes).
TEST(ExecuteCommand, AFullStandardOutputIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  fs::path many = fs::path(::testing::TempDir()) / "execute_many.csv";
  {
    std::ofstream m(many);
    for (int i = 0; i < 4000; ++i) m << "0.5,-0.25,0,0.75,0,0,0,0,0,0,0," << (i % 2 ? 1 : -1) << "\n";
  }
  for (const std::string& input : {kExamples, many.string()}) {
    SCOPED_TRACE(input);
    auto r = testing::run_tooluse_into("execute --input " + input, "/dev/full");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "tooluse: error: cannot write to standard output: No space left on device\n");
  }
  auto whole = run_tooluse("execute --input " + many.string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_GT(whole.out.size(), std::size_t(1) << 20) << "more than one chunk";
}

TEST(ExecuteCommand, BadInputGivesAMessageAndExitCodeOne) {
  struct Case {
    std::string args, stdin_text, message;
  };
  const std::string zero12 = "0,0,0,0,0,0,0,0,0,0,0,0\n";
  const Case cases[] = {
      {"execute", "0,0,0\n", "tooluse: error: <stdin>:1: expected 12 motor values, found 3\n"},
      {"execute", zero12 + "# c\n0,0,0,0,x,0,0,0,0,0,0,0\n",
       "tooluse: error: <stdin>:3: value 5 'x' is not a number\n"},
      {"execute", "0,0,0,0,0,0,0,0,0,0,0,inf\n",
       "tooluse: error: <stdin>:1: value 12 'inf' is not finite (NaN and infinity are not motor "
       "values)\n"},
      {"execute --contact physical", zero12,
       "tooluse: error: the analytic engine has no contact mode (got 'physical'); use --engine "
       "box2d\n"},
      {"execute --engine ode", zero12,
       "tooluse: error: unknown engine 'ode' (known: analytic, box2d)\n"},
      {"execute --profile nope", zero12,
       "tooluse: error: unknown profile 'nope' (known: cogsci2016, iros2016, paper; or give a path to a "
       ".toml file)\n"},
      {"execute --input /no/such.csv", "", "tooluse: error: cannot read '/no/such.csv'\n"},
  };
  for (const Case& c : cases) {
    auto r = run_tooluse(c.args, c.stdin_text);
    EXPECT_EQ(r.exit_code, 1) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

TEST(ExecuteCommand, BadProfileFileNamesFileLineAndKey) {
  fs::path p = fs::path(::testing::TempDir()) / "broken_profile.toml";
  std::ifstream in(std::string(TOOLUSE_SOURCE_DIR) + "/assets/profiles/paper.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("weight_scale = 200.0"), 20, "weight_scale = -200.0");
  std::ofstream(p) << s;
  auto r = run_tooluse("execute --profile " + p.string(), "0,0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(p.string() + ":8: environment.dmp.weight_scale: must be > 0, got -200"),
            std::string::npos)
      << r.err;
}

TEST(ExecuteCommand, UnknownOptionIsAUsageError) {
  auto r = run_tooluse("execute --frobnicate");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace tooluse::apps
