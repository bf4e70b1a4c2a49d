// `tooluse render` as a user runs it: pictures, and clear errors with a
// non-zero exit and no file left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/png_reader.h"

namespace tooluse::render {
namespace {

namespace fs = std::filesystem;

const char* kMovement =
    "0.553673,0.525472,0.075942,0.920128,-0.269087,-0.038070,-0.377085,-0.703693,-0.730274,"
    "0.434418,-0.070703,-0.767364";

struct RunResult {
  int status = 0;
  std::string err;
};

// A name of its own per test and process: ctest runs tests in parallel.
std::string unique(const std::string& stem) {
  return stem + "_" + testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
         std::to_string(::getpid());
}

RunResult run(const std::string& args) {
  const fs::path err = fs::path(testing::TempDir()) / (unique("render_stderr") + ".txt");
  const std::string cmd =
      std::string(TOOLUSE_BIN) + " render " + args + " >/dev/null 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}

class RenderCommandTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / unique("render_cmd");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Every entry of the folder (temporaries included).
  std::vector<std::string> entries(const fs::path& d) const {
    std::vector<std::string> out;
    if (!fs::exists(d)) return out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  void expect_error(const std::string& args, const std::string& message) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("tooluse: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(entries(dir_).empty()) << args << ": something was left behind";
  }
  fs::path dir_;
};

TEST_F(RenderCommandTest, RestFrameSnapshotAndFrames) {
  const fs::path rest = dir_ / "rest.png";
  ASSERT_EQ(run("--step rest --size 320x240 --output " + rest.string()).status, 0);
  const Image im = read_png(rest);
  EXPECT_EQ(im.width, 320);
  EXPECT_EQ(im.height, 240);

  const fs::path snap = dir_ / "snap.png";
  ASSERT_EQ(run(std::string("--motor ") + kMovement + " --snapshots 5 --size 200x200 --output " +
                snap.string())
                .status,
            0);
  EXPECT_EQ(read_png(snap).width, 200);

  const fs::path frames = dir_ / "frames";
  ASSERT_EQ(
      run(std::string("--motor ") + kMovement + " --size 64x64 --frames " + frames.string()).status,
      0);
  const std::vector<std::string> names = entries(frames);
  ASSERT_EQ(names.size(), 50u) << "every step, no temporaries";
  EXPECT_EQ(names.front(), "frame_0000.png");
  EXPECT_EQ(names.back(), "frame_0049.png");
  EXPECT_EQ(read_png(frames / "frame_0049.png").width, 64);
}

TEST_F(RenderCommandTest, InputFileAndLine) {
  const fs::path csv = fs::path(testing::TempDir()) / (unique("moves") + ".csv");  // outside dir_
  std::ofstream(csv) << "# two movements\n0,0,0,0,0,0,0,0,0,0,0,0\n\n" << kMovement << "\n";
  const fs::path a = dir_ / "a.png";
  const fs::path b = dir_ / "b.png";
  const fs::path c = dir_ / "c.png";
  ASSERT_EQ(
      run("--input " + csv.string() + " --line 2 --size 100x100 --output " + a.string()).status, 0);
  ASSERT_EQ(
      run(std::string("--motor ") + kMovement + " --size 100x100 --output " + b.string()).status,
      0);
  ASSERT_EQ(run("--input " + csv.string() + " --size 100x100 --output " + c.string()).status, 0);
  EXPECT_EQ(read_png(a).rgba, read_png(b).rgba) << "line 2 is the second motor vector";
  EXPECT_NE(read_png(a).rgba, read_png(c).rgba);
  fs::remove(csv);
  fs::remove(a);
  fs::remove(b);
  fs::remove(c);
  std::ofstream(csv) << kMovement << "\n";
  expect_error("--input " + csv.string() + " --line 3 --output " + (dir_ / "x.png").string(),
               "--line 3");
  fs::remove(csv);
}

TEST_F(RenderCommandTest, UnwritableOutputPath) {
  expect_error("--step rest --output " + (dir_ / "missing" / "x.png").string(), "cannot write");
}

TEST_F(RenderCommandTest, ZeroOrHugeSize) {
  const std::string out = " --output " + (dir_ / "x.png").string();
  expect_error("--size 0x800" + out, "--size '0x800'");
  expect_error("--size 800x100000" + out, "16..4096");
  expect_error("--size 800" + out, "expected WxH");
  expect_error("--size -5x5" + out, "expected WxH");
}

TEST_F(RenderCommandTest, InvertedOrMalformedView) {
  const std::string out = " --output " + (dir_ / "x.png").string();
  expect_error("--view=1,-1,0,1" + out, "inverted");
  expect_error("--view=-1,1,0" + out, "4 numbers");
  expect_error("--view=-1,1,a,1" + out, "'a' is not a number");
}

TEST_F(RenderCommandTest, StepOutsideTheMovement) {
  const std::string common =
      std::string(" --motor ") + kMovement + " --output " + (dir_ / "x.png").string();
  expect_error("--step 50" + common, "0..49");
  expect_error("--step -1" + common, "0..49");
  expect_error("--step last" + common, "'rest' or a step");
  expect_error("--snapshots 51" + common, "1..50");
  expect_error("--snapshots 0" + common, "--snapshots 0: expected 1..50");
}

TEST_F(RenderCommandTest, BadMovementsAndCombinations) {
  const std::string out = " --output " + (dir_ / "x.png").string();
  expect_error("--motor 1,2,3" + out, "--motor");
  expect_error("--motor " + std::string(kMovement) + ",0.5" + out, "--motor");
  expect_error("--snapshots 4" + out, "no movement given");
  expect_error("--step 3", "--output FILE is required");
  expect_error("--engine analytic --contact physical --step rest" + out, "contact");
  expect_error("--style /nonexistent.toml --step rest" + out, "style");
}

// The pictures are PNG: a name that says otherwise (x.jpg, or no extension)
// is refused before anything is drawn. The extension's case is the file
// system's business: X.PNG is a PNG named as one.
TEST_F(RenderCommandTest, OutputIsNamedPng) {
  for (const char* name : {"x.jpg", "x.jpeg", "x", "x.png.gif", "png", ".png.txt"}) {
    const fs::path out = dir_ / name;
    expect_error(
        "--step rest --output " + out.string(),
        "--output '" + out.string() + "': tooluse render writes PNG pictures; name the file .png");
  }
  const fs::path upper = dir_ / "X.PNG";
  ASSERT_EQ(run("--step rest --size 32x32 --output " + upper.string()).status, 0);
  EXPECT_EQ(read_png(upper).width, 32);
  fs::remove(upper);
}

TEST_F(RenderCommandTest, FailedFramesLeaveNoPartialSequence) {
  // An unwritable place for the folder: nothing is created.
  const fs::path blocker = dir_ / "file";
  std::ofstream(blocker) << "x";
  const RunResult r =
      run(std::string("--motor ") + kMovement + " --frames " + (blocker / "frames").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"file"});
  fs::remove(blocker);
  // A bad option after the folder is named: the folder is not even created.
  expect_error(
      std::string("--motor ") + kMovement + " --size 0x0 --frames " + (dir_ / "f").string(),
      "--size");
}

TEST_F(RenderCommandTest, HelpReadsWell) {
  const fs::path out = dir_ / "help.txt";
  const int raw =
      std::system((std::string(TOOLUSE_BIN) + " render --help > " + out.string()).c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 0);
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  for (const char* word : {"--step", "--snapshots", "--frames", "--motor", "--input", "--line",
                           "--size", "--view", "--output", "--profile", "--engine", "--contact"}) {
    EXPECT_NE(s.str().find(word), std::string::npos) << word;
  }
  fs::remove(out);
}

}  // namespace
}  // namespace tooluse::render
