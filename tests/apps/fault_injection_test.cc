// Fault injection on the file system (docs/reliability.md §3): a full disk,
// an output folder made read-only or removed mid-run, two sweeps on one
// folder. Each ends with a clear error and exit 1, nothing half-written,
// and the files of an uninterrupted run once the fault is gone. (Signals
// and kills are injected in sweep_command_test.cc.)
//
// The full disk is a small tmpfs this test mounts, which needs root (or
// CAP_SYS_ADMIN): without it the test is skipped and says so. The
// read-only folder is chmod's; root writes through any mode, so as root the
// run is made by the unprivileged user `nobody` instead.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <thread>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::result_files;
using testing::run_tooluse;
using testing::slurp;
using testing::spawn_tooluse;

constexpr uid_t kNobody = 65534;

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("fault_" + name);
  fs::remove_all(d);
  return d;
}

// Waits until `p` exists (false after a minute).
bool wait_for(const fs::path& p) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(p)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int exit_code_of(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Files a failed write may leave: AtomicFile's temporaries are removed.
std::vector<std::string> temporaries(const fs::path& root) {
  std::vector<std::string> found;
  if (!fs::exists(root)) return found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

// A tmpfs of `kib` KiB mounted on a fresh folder while it lives. The folder
// is at a fixed place in the system's temporary folder, not in this
// process's own (tests/temp_folder.cc), so that the next run unmounts what a
// killed test left mounted.
class SmallDisk {
 public:
  explicit SmallDisk(const std::string& name) : dir_(place(name)) {
    umount2(dir_.c_str(), MNT_DETACH);  // a killed test's
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~SmallDisk() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // "" when mounted, else why not.
  std::string mount_size(long kib) {
    const std::string options = "size=" + std::to_string(kib) + "k,mode=0755";
    const unsigned long flags = mounted_ ? MS_REMOUNT : 0;
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", flags, options.c_str()) != 0) {
      return std::strerror(errno);
    }
    mounted_ = true;
    return "";
  }
  const fs::path& dir() const { return dir_; }

 private:
  static fs::path place(const std::string& name) {
    const char* shared = std::getenv("TOOLUSE_TEST_SHARED_TMPDIR");
    return fs::path(shared != nullptr && *shared != '\0' ? shared : ::testing::TempDir()) /
           ("tooluse_fault_" + name);
  }
  fs::path dir_;
  bool mounted_ = false;
};

const std::string kRun =
    "run --condition H1 --iterations 3000 --seed 5 --measure-every 1000 --checkpoint-every 500 "
    "--out ";

// The disk fills at every moment of a run in turn: a tmpfs from 16 KiB up,
// 25 % larger each time until the run fits (the disk fills in the config
// and the dataset log), then the smallest size that fits (to a page) and 24
// sizes a page apart below it (it fills in the final snapshot, the tables,
// provenance.json). Each time: exit 1 with the system's reason and the
// file, every result file present whole (equal to the uninterrupted run's),
// no temporary left; then, with space back, --resume ends with the
// uninterrupted files.
TEST(FaultInjection, ADiskFullAtAnyMomentLosesNothingAndResumes) {
  SmallDisk disk("disk_full");
  if (const std::string why = disk.mount_size(16); !why.empty()) {
    GTEST_SKIP() << "cannot mount a tmpfs (" << why << "): needs root or CAP_SYS_ADMIN";
  }
  const fs::path reference = fresh("disk_full_reference");
  ASSERT_EQ(run_tooluse(kRun + reference.string()).exit_code, 0);
  const auto expected = result_files(reference);
  std::set<std::string> failed_writes;  // the file each failure names
  int failures = 0;
  // True if the run fitted in `kib` KiB; checks what a failure left.
  auto fits = [&](long kib) {
    SCOPED_TRACE("tmpfs of " + std::to_string(kib) + " KiB");
    const fs::path out = disk.dir() / "run";
    fs::remove_all(out);  // first: a tmpfs cannot shrink below what it holds
    EXPECT_EQ(disk.mount_size(kib), "");
    auto r = run_tooluse(kRun + out.string());
    const bool fitted = r.exit_code == 0;
    if (!fitted) {
      ++failures;
      EXPECT_EQ(r.exit_code, 1) << r.err;
      EXPECT_NE(r.err.find("tooluse: error: "), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
      const std::size_t quote = r.err.find('\'');
      if (quote != std::string::npos) {
        const std::string named = r.err.substr(quote + 1, r.err.find('\'', quote + 1) - quote - 1);
        failed_writes.insert(fs::path(named).filename().string());
      }
      for (const auto& [name, text] : result_files(out)) {
        EXPECT_TRUE(expected.count(name)) << name;
        if (expected.count(name)) {
          EXPECT_EQ(text, expected.at(name)) << name << " is half-written";
        }
      }
      EXPECT_EQ(temporaries(out), std::vector<std::string>{});
      // Space back: the same command with --resume finishes the run.
      EXPECT_EQ(disk.mount_size(64 * 1024), "");
      auto resumed = run_tooluse(kRun + out.string() + " --resume");
      EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
    }
    EXPECT_EQ(result_files(out), expected);
    return fitted;
  };
  long failed = 0, fitted = 16;
  while (!fits(fitted)) {
    failed = fitted;
    fitted = fitted * 5 / 4 + 4;
    ASSERT_LT(fitted, 64 * 1024) << "a 3000-iteration run does not fit in 64 MiB";
  }
  while (fitted - failed > 4) {  // the smallest size that fits, to a page
    const long mid = (failed + fitted) / 2 / 4 * 4;
    (fits(mid) ? fitted : failed) = mid;
  }
  for (long kib = fitted - 4; kib >= fitted - 96; kib -= 4) EXPECT_FALSE(fits(kib));
  EXPECT_GE(failures, 30);
  // The disk filled in the log, a snapshot and the final tables at least.
  const std::string where = ::testing::PrintToString(failed_writes);
  EXPECT_TRUE(failed_writes.count("datasets.log")) << where;
  EXPECT_TRUE(failed_writes.count("state.bin")) << where;
  EXPECT_TRUE(failed_writes.count("interests.csv") || failed_writes.count("babbling.csv")) << where;
  std::printf("disk full: %d failed runs (the smallest tmpfs that fits: %ld KiB), in %s\n",
              failures, fitted, where.c_str());
}

// The run folder made read-only mid-run (chmod -R a-w): the next snapshot
// cannot be written; exit 1 naming it; writable again, --resume ends with
// the uninterrupted files.
TEST(FaultInjection, AFolderMadeReadOnlyMidRunStopsTheRunThatResumesOnceWritable) {
  const std::string args =
      "run --condition H1 --iterations 40000 --seed 6 --measure-every 10000 "
      "--checkpoint-every 1000 --out ";
  const fs::path reference = fresh("readonly_reference");
  ASSERT_EQ(run_tooluse(args + reference.string()).exit_code, 0);
  const fs::path home = fresh("readonly");
  const fs::path out = home / "run";
  fs::create_directories(home);
  const int uid = geteuid() == 0 ? static_cast<int>(kNobody) : -1;
  if (uid >= 0) {
    ASSERT_EQ(chown(home.c_str(), kNobody, kNobody), 0);
  }
  const std::string log = (home.parent_path() / "fault_readonly.log").string();
  if (uid >= 0 && exit_code_of(spawn_tooluse("conditions", log, uid)) != 0) {
    GTEST_SKIP() << "the user nobody cannot run " << TOOLUSE_BIN
                 << " from here (a folder on the way is not theirs to enter?): " << slurp(log);
  }
  pid_t pid = spawn_tooluse(args + out.string(), log, uid);
  if (!wait_for(out / ".checkpoint" / "state.bin")) {
    kill(-pid, SIGKILL);
    exit_code_of(pid);
    FAIL() << "no snapshot within a minute: " << slurp(log);
  }
  auto set_writable = [&](bool writable) {
    for (const fs::path& p : {out, out / ".checkpoint"}) {
      fs::permissions(p, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                      writable ? fs::perm_options::add : fs::perm_options::remove);
    }
  };
  set_writable(false);
  EXPECT_EQ(exit_code_of(pid), 1) << slurp(log);
  const std::string err = slurp(log);
  EXPECT_NE(err.find("tooluse: error: cannot write '" + (out / ".checkpoint/state.bin").string() +
                     "': Permission denied"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out / "provenance.json"));
  set_writable(true);
  EXPECT_EQ(temporaries(out), std::vector<std::string>{});
  pid = spawn_tooluse(args + out.string() + " --resume", log, uid);
  ASSERT_EQ(exit_code_of(pid), 0) << slurp(log);
  EXPECT_EQ(result_files(out), result_files(reference));
}

// The run folder removed mid-run: the run stops at its next write with exit
// 1 naming it, and does not bring the folder back half-made; the same
// command then starts over and ends with the uninterrupted files.
TEST(FaultInjection, AFolderRemovedMidRunStopsTheRunAndIsNotRecreated) {
  const std::string args =
      "run --condition H1 --iterations 40000 --seed 7 --measure-every 10000 "
      "--checkpoint-every 1000 --out ";
  const fs::path reference = fresh("vanished_reference");
  ASSERT_EQ(run_tooluse(args + reference.string()).exit_code, 0);
  const fs::path out = fresh("vanished");
  const std::string log = (fs::path(::testing::TempDir()) / "fault_vanished.log").string();
  pid_t pid = spawn_tooluse(args + out.string(), log);
  ASSERT_TRUE(wait_for(out / ".checkpoint" / "state.bin")) << slurp(log);
  // The run may be creating a file in it meanwhile: remove until gone.
  for (int k = 0; k < 100 && fs::exists(out); ++k) {
    std::error_code ec;
    fs::remove_all(out, ec);
  }
  ASSERT_FALSE(fs::exists(out));
  EXPECT_EQ(exit_code_of(pid), 1) << slurp(log);
  const std::string err = slurp(log);
  EXPECT_NE(err.find("tooluse: error: "), std::string::npos) << err;
  EXPECT_NE(err.find(out.string()), std::string::npos) << err;
  EXPECT_NE(err.find("No such file or directory"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  auto again = run_tooluse(args + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(result_files(out), result_files(reference));
}

// A second sweep on a folder a sweep is writing is refused at once and
// touches nothing; the first ends with the files of a sweep run alone.
TEST(FaultInjection, ASecondSweepOnAFolderInUseIsRefusedAndChangesNothing) {
  const std::string args =
      "sweep --conditions H1,H0-GB --trials 2 --iterations 15000 --jobs 1 --measure-every 5000 "
      "--checkpoint-every 1000 --out ";
  const fs::path reference = fresh("two_sweeps_reference");
  ASSERT_EQ(run_tooluse(args + reference.string()).exit_code, 0);
  const fs::path out = fresh("two_sweeps");
  const std::string log = (fs::path(::testing::TempDir()) / "fault_two_sweeps.log").string();
  pid_t first = spawn_tooluse(args + out.string(), log);
  ASSERT_TRUE(wait_for(out / "H1" / "trial-00" / ".checkpoint" / "state.bin")) << slurp(log);
  auto second = run_tooluse(args + out.string());
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_NE(second.err.find("tooluse: error: '" + out.string() +
                            "' is in use by another tooluse process (a sweep into this folder "
                            "already running?)"),
            std::string::npos)
      << second.err;
  EXPECT_EQ(exit_code_of(first), 0) << slurp(log);
  EXPECT_EQ(result_files(out), result_files(reference));
  EXPECT_FALSE(fs::exists(out / ".lock"));  // a sweep that ended leaves no lock file
  // And once it ended, the same command finds everything finished.
  auto after = run_tooluse(args + out.string());
  EXPECT_EQ(after.exit_code, 0) << after.err;
  EXPECT_NE(after.err.find("4 already finished"), std::string::npos) << after.err;
}

}  // namespace
}  // namespace tooluse::apps
