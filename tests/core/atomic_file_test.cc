#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace tooluse::core {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("tooluse_atomic_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, CommitRenamesIntoPlace) {
  fs::path d = fresh_dir("commit");
  {
    AtomicFile f(d / "out.csv");
    f.stream() << "a,b\n";
    EXPECT_FALSE(fs::exists(d / "out.csv")) << "visible before commit";
    EXPECT_TRUE(fs::exists(f.temporary_path()));
    f.commit();
  }
  EXPECT_EQ(read(d / "out.csv"), "a,b\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, WithoutCommitNothingIsLeftAndTheOldFileSurvives) {
  fs::path d = fresh_dir("abort");
  write_file_atomically(d / "out.csv", "old\n");
  {
    AtomicFile f(d / "out.csv");
    f.stream() << "new, half written";
  }
  EXPECT_EQ(read(d / "out.csv"), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, UnwritableFolderIsAnErrorNamingThePath) {
  try {
    AtomicFile f("/nonexistent-folder/x.csv");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace tooluse::core
