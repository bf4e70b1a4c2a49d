// Every test binary's temporary files in a folder of its own process,
// removed when its tests end: the tests write profiles, run folders and
// captured output under testing::TempDir() and std::filesystem's
// temp_directory_path(), one name per process, and a run of the suite left
// about 800 of them in /tmp. Both read the environment (TEST_TMPDIR,
// TMPDIR), set here before the first test; `tooluse` processes a test
// starts inherit it. TOOLUSE_TEST_SHARED_TMPDIR keeps the system's folder,
// for what must outlive a killed process (FaultInjection's tmpfs mount).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace {

namespace fs = std::filesystem;

class TempFolder final : public ::testing::Environment {
 public:
  void SetUp() override {
    std::error_code ec;
    const fs::path base = fs::temp_directory_path(ec);
    if (ec) return;  // no temp folder at all: the tests report their own errors
    folder_ = base / ("tooluse-tests-" + std::to_string(::getpid()));
    fs::remove_all(folder_, ec);
    if (!fs::create_directories(folder_, ec) || ec) {
      folder_.clear();
      return;
    }
    // Writable by a run that drops root's rights (FaultInjection's, as
    // nobody, writes its log here).
    fs::permissions(folder_, fs::perms::all, ec);
    ::setenv("TOOLUSE_TEST_SHARED_TMPDIR", base.c_str(), 1);
    ::setenv("TEST_TMPDIR", folder_.c_str(), 1);
    ::setenv("TMPDIR", folder_.c_str(), 1);
  }
  void TearDown() override {
    if (folder_.empty()) return;
    std::error_code ec;
    fs::remove_all(folder_, ec);
  }

 private:
  fs::path folder_;
};

// Registered before main() runs the tests (gtest_main).
const ::testing::Environment* const kTempFolder =
    ::testing::AddGlobalTestEnvironment(new TempFolder);

}  // namespace
