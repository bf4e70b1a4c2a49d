#include "core/folder_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace tooluse::core {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("tooluse_lock_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(FolderLock, ASecondHolderIsRefusedUntilTheFirstLetsGo) {
  const fs::path d = fresh("twice");
  {
    FolderLock first(d);
    EXPECT_TRUE(first.held());
    try {
      FolderLock second(d);
      FAIL() << "locked twice";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by another tooluse process"),
                std::string::npos)
          << e.what();
    }
  }
  FolderLock again(d);  // released with the first
  EXPECT_TRUE(again.held());
  EXPECT_TRUE(fs::exists(d / FolderLock::kFileName));
  again.remove();
  EXPECT_TRUE(fs::is_empty(d)) << "remove() leaves no lock file";
  EXPECT_FALSE(again.held());
}

TEST(FolderLock, ALeftOverLockFileOfAKilledProcessDoesNotLock) {
  const fs::path d = fresh("leftover");
  std::ofstream(d / FolderLock::kFileName) << "";
  FolderLock lock(d);
  EXPECT_TRUE(lock.held());
}

TEST(FolderLock, AnotherProcessIsRefusedToo) {
  const fs::path d = fresh("process");
  FolderLock lock(d);
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      FolderLock other(d);
      _exit(0);
    } catch (const InputError&) {
      _exit(7);
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST(FolderLock, OnlyItsOwnEmptyLockFileCountsAsNothing) {
  const fs::path d = fresh("only_lock");
  EXPECT_TRUE(FolderLock::holds_only_a_lock_file(d));
  { FolderLock lock(d); }  // the file stays, as after a kill
  EXPECT_TRUE(FolderLock::holds_only_a_lock_file(d));
  std::ofstream(d / ".lock") << "a user's file of that name\n";
  EXPECT_FALSE(FolderLock::holds_only_a_lock_file(d));
  fs::remove(d / ".lock");
  fs::create_directory(d / ".lock");
  EXPECT_FALSE(FolderLock::holds_only_a_lock_file(d));
  fs::remove(d / ".lock");
  std::ofstream(d / "notes.txt") << "x";
  EXPECT_FALSE(FolderLock::holds_only_a_lock_file(d));
  fs::remove_all(d);
}

TEST(FolderLock, AMissingFolderIsAnError) {
  EXPECT_THROW(FolderLock(fs::temp_directory_path() / "tooluse_no_such_folder_xyz"), InputError);
}

}  // namespace
}  // namespace tooluse::core
