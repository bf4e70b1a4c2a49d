#include "core/output_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace tooluse::core {
namespace {

namespace fs = std::filesystem;

// A folder of this test's, and the working folder moved into it while it lives.
class OutputFolderTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::canonical(fs::temp_directory_path()) /
           ("tooluse_output_folder_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "a" / "b");
    old_ = fs::current_path();
    fs::current_path(dir_ / "a");
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }
  fs::path dir_, old_;
};

TEST_F(OutputFolderTest, OneFolderHasOneResolvedPathHoweverItIsSpelt) {
  fs::create_directory_symlink(dir_ / "a" / "b", dir_ / "link");
  const fs::path b = dir_ / "a" / "b";
  for (const fs::path& p : {fs::path("b"), fs::path("./b/"), fs::path("b/../b"),
                           fs::path("../a/b"), dir_ / "link", b}) {
    EXPECT_EQ(resolved_path(p), b) << p;
  }
  EXPECT_EQ(resolved_path("."), dir_ / "a");
  EXPECT_EQ(resolved_path("new/deeper/.."), dir_ / "a" / "new") << "what does not exist yet";
  EXPECT_EQ(resolved_path(dir_ / "link" / "new"), b / "new");
}

TEST_F(OutputFolderTest, AFolderInsideARunOrAReportFolderIsRefused) {
  EXPECT_NO_THROW(refuse_inside_run_or_report("b/new", "--out"));
  // Another program's config.json (a project's own) is not a run folder's.
  std::ofstream(dir_ / "a" / kRunConfigName) << "{\"editor\": \"vim\"}";
  EXPECT_FALSE(is_run_folder(dir_ / "a"));
  EXPECT_NO_THROW(refuse_inside_run_or_report("b/new", "--out"));
  std::ofstream(dir_ / "a" / kRunConfigName) << "not json at all";
  EXPECT_NO_THROW(refuse_inside_run_or_report("b/new", "--out"));
  std::ofstream(dir_ / "a" / kRunConfigName) << "{\"condition\": \"H1\", \"seed\": 3}";
  EXPECT_TRUE(is_run_folder(dir_ / "a"));
  try {
    refuse_inside_run_or_report("b/new", "--out");
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--out 'b/new' lies inside the run folder '" +
                                         (dir_ / "a").string() +
                                         "' (it holds config.json); choose a folder outside it");
  }
  // The folder itself may be a run folder (a run resumed in its own folder).
  EXPECT_NO_THROW(refuse_inside_run_or_report(".", "--out"));
  fs::remove(dir_ / "a" / kRunConfigName);
  std::ofstream(dir_ / "a" / "b" / kReportMarkerName) << "{}";
  EXPECT_THROW(refuse_inside_run_or_report("b/c/d", "--frames"), InputError);
  EXPECT_NO_THROW(refuse_inside_run_or_report("b", "--frames"));
}

}  // namespace
}  // namespace tooluse::core
