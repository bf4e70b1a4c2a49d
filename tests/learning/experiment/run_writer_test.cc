#include "learning/experiment/run_writer.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

const char* const kTables[] = {"exploration.csv", "babbling.csv",     "behaviours.csv",
                               "interests.csv",   "tool_choices.csv", "sphere_positions.csv"};

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("tooluse_run_writer_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Every file of `dir`, by name.
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    files[e.path().filename().string()] = s.str();
  }
  return files;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::unique_ptr<Trial> finished_trial(std::int64_t iterations) {
  TrialConfig c;
  c.condition = "H1";
  c.iterations = iterations;
  c.seed = 3;
  auto t = std::make_unique<Trial>(c);
  while (!t->finished()) t->step();
  return t;
}

// The tables of `t` in a fresh folder named after `name`.
fs::path tables_in(const std::string& name, const Trial& t) {
  const fs::path dir = fresh_dir(name);
  write_tables(t, dir);
  return dir;
}

TEST(RunWriter, WritesTheSixTablesWhole) {
  const auto trial = finished_trial(400);
  const fs::path dir = tables_in("whole", *trial);
  const auto files = files_of(dir);
  ASSERT_EQ(files.size(), std::size(kTables));
  for (const char* name : kTables) {
    ASSERT_TRUE(files.count(name)) << name;
    EXPECT_EQ(files.at(name).back(), '\n') << name;
  }
  EXPECT_EQ(files.at("babbling.csv").substr(0, 17), "iteration,module\n");
  EXPECT_EQ(lines(files.at("babbling.csv")), 1u + 400u);  // the header, a row an iteration
  EXPECT_EQ(lines(files.at("exploration.csv")), 1u + 2u * ExplorationMeasure::kSpaces);
  fs::remove_all(dir);
}

// A write that fails half-way (here the process's file size limit, which
// needs no privilege; a full disk is tests/apps/fault_injection_test.cc)
// is an error naming the file and the system's reason; every table already
// in the folder is left whole and no temporary is left.
TEST(RunWriter, AFailedWriteNamesTheFileAndLeavesTheFolderWhole) {
  const auto trial = finished_trial(400);
  const fs::path dir = tables_in("fails", *trial);
  const auto before = files_of(dir);
  ASSERT_GT(before.at("babbling.csv").size(), 2000u);

  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 2000;  // bytes: babbling.csv is larger
  auto* const old_handler = signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_tables(*trial, dir);
  } catch (const core::InputError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  signal(SIGXFSZ, old_handler);

  EXPECT_NE(message.find("cannot write '"), std::string::npos) << message;
  EXPECT_NE(message.find(".csv': File too large"), std::string::npos) << message;
  const auto after = files_of(dir);
  std::vector<std::string> names, names_before;
  for (const auto& [name, text] : after) names.push_back(name);
  for (const auto& [name, text] : before) names_before.push_back(name);
  EXPECT_EQ(names, names_before);  // no temporary left
  for (const auto& [name, text] : before) {
    EXPECT_TRUE(after.count(name) && after.at(name) == text) << name << " is not whole";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tooluse::learning
