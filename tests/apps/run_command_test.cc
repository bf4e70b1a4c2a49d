// `tooluse run` as a user runs it: its progress lines after a resume.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::result_files;
using testing::run_tooluse;
using testing::slurp;

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("run_" + name);
  fs::remove_all(d);
  return d;
}

// Waits (up to a minute) for `path` to exist.
bool wait_for(const fs::path& path) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(path) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return fs::exists(path);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Right after a resume the rate was the resumed iterations over this
// process's first milliseconds (41404546 it/s, 0 s left): rates and time
// left are of this process's own iterations.
TEST(RunCommand, ProgressAfterAResumeCountsOnlyThisProcesssIterations) {
  const fs::path out = fresh("resumed");
  // The first snapshot is at 10 000 main iterations: resumed from there (or
  // from 20 000), however fast this machine or build is.
  const std::string args =
      "run --condition H1 --iterations 60000 --seed 2 --checkpoint-every 10000 --out " +
      out.string();
  const std::string log = out.string() + ".log";
  const pid_t pid = testing::spawn_tooluse(args, log);
  ASSERT_TRUE(wait_for(out / ".checkpoint/state.bin"));
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  fs::remove(log);
  ASSERT_FALSE(fs::exists(out / "provenance.json")) << "stopped mid-run";

  auto r = run_tooluse(args + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto provenance = nlohmann::json::parse(slurp((out / "provenance.json").string()));
  const double resumed = provenance["resumed_from_iteration"].get<double>();
  const double own_rate = provenance["iterations_per_second"].get<double>();
  ASSERT_GT(resumed, 10000) << "resumed well into the run";
  const std::regex line(R"(tooluse run: (\d+)/60100 iterations, (- it/s|(\d+) it/s), (.*) left)");
  const std::vector<std::string> lines = lines_of(r.err);
  ASSERT_GE(lines.size(), 2u) << r.err;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(lines[k], m, line)) << lines[k];
    const bool last = k + 1 == lines.size();
    if (k == 0) {
      EXPECT_EQ(m[2], "- it/s") << "one report: no rate yet\n" << r.err;
      EXPECT_EQ(m[4], "time") << "nor time left\n" << r.err;
    }
    if (m[3].matched) {
      EXPECT_LT(std::stod(m[3]), 2 * own_rate) << lines[k] << "\n" << r.err;
    }
    if (last) {
      EXPECT_EQ(m[1], "60100");
      EXPECT_NEAR(std::stod(m[3]), own_rate, 0.25 * own_rate) << r.err;
      EXPECT_EQ(m[4], "0 s");
    }
  }
}

}  // namespace
}  // namespace tooluse::apps
