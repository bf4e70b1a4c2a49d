// `tooluse render` as a user runs it: pictures, and clear errors with a
// non-zero exit and no file left behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/png_reader.h"
#include "tests/tree_snapshot.h"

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

// Where the render writes: --output replaces only a PNG it wrote (its
// "Software" text chunk says "tooluse render"), --frames writes only into a
// new or empty folder or one of its own frames. Each refusal: one error
// line, exit 1, every file left as it was.
::testing::AssertionResult refused(const RunResult& r, const std::string& why) {
  const bool one_line = !r.err.empty() && r.err.find('\n') == r.err.size() - 1;
  if (r.status == 1 && one_line && r.err.rfind("tooluse: error: ", 0) == 0 &&
      r.err.find(why) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "exit " << r.status << ", stderr:\n" << r.err;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_render_text_chunk(const fs::path& png) {
  return bytes_of(png).find(std::string("tEXtSoftware\0tooluse render", 27)) != std::string::npos;
}

const fs::path kOldPng = fs::path(TOOLUSE_SOURCE_DIR) / "docs/gallery/rest.png";

TEST_F(RenderCommandTest, OutputOntoAFileItDidNotWriteIsRefused) {
  std::ofstream(dir_ / "notes.png") << "my notes\n";  // a user's file of a PNG's name
  fs::copy_file(kOldPng, dir_ / "photo.png");  // a PNG, but not one this render wrote
  const auto before = tooluse::test_tree::tree_snapshot(dir_);
  for (const char* name : {"notes.png", "photo.png"}) {
    EXPECT_TRUE(refused(run("--step rest --size 32x32 --output " + (dir_ / name).string()),
                        "exists and is not a PNG written by tooluse render"))
        << name;
  }
  EXPECT_EQ(tooluse::test_tree::tree_snapshot(dir_), before);
}

TEST_F(RenderCommandTest, OutputInsideARunOrReportFolderIsRefused) {
  // A run's .checkpoint is removed whole when the run ends; a report folder
  // is replaced whole by the next report. Was: written there.
  const fs::path run_folder = dir_ / "run";
  fs::create_directories(run_folder / ".checkpoint");
  std::ofstream(run_folder / "config.json") << "{\"condition\": \"H1\", \"seed\": 0}\n";
  const fs::path report = dir_ / "rep";
  fs::create_directories(report / "figures");
  std::ofstream(report / ".tooluse-report") << "{}\n";
  const auto before = tooluse::test_tree::tree_snapshot(dir_);
  EXPECT_TRUE(refused(run("--step rest --size 16x16 --output " +
                          (run_folder / ".checkpoint" / "mine.png").string()),
                      "lies inside the run folder"));
  EXPECT_TRUE(refused(run("--step rest --size 16x16 --output " +
                          (report / "figures" / "x.png").string()),
                      "lies inside the report folder"));
  EXPECT_EQ(tooluse::test_tree::tree_snapshot(dir_), before);
}

TEST_F(RenderCommandTest, OutputReplacesItsOwnPng) {
  const fs::path png = dir_ / "x.png";
  ASSERT_EQ(run("--step rest --size 32x32 --output " + png.string()).status, 0);
  EXPECT_TRUE(has_render_text_chunk(png));
  const RunResult again = run("--step rest --size 48x32 --output " + png.string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_png(png).width, 48);
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"x.png"});
}

TEST_F(RenderCommandTest, OutputIntoAFifoIsWrittenIntoNotReplaced) {
  const fs::path fifo = dir_ / "x.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // the PNG fits its buffer
  ASSERT_GE(reader, 0);
  const RunResult r = run("--step rest --size 16x16 --no-caption --output " + fifo.string());
  std::string got;
  char buffer[4096];
  for (ssize_t n; (n = ::read(reader, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
  ::close(reader);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(got.substr(0, 4), "\x89PNG");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"x.fifo"});
}

TEST_F(RenderCommandTest, FramesIntoAFolderOfOtherFilesAreRefused) {
  const std::string movement = std::string("--motor ") + kMovement + " --size 32x32 --frames ";
  const fs::path user = dir_ / "user";
  fs::create_directories(user);
  std::ofstream(user / "notes.txt") << "my notes\n";
  const fs::path lookalike = dir_ / "lookalike";  // a frame's name, someone else's picture
  fs::create_directories(lookalike);
  fs::copy_file(kOldPng, lookalike / "frame_0003.png");
  const fs::path run_folder = dir_ / "run";
  fs::create_directories(run_folder);
  std::ofstream(run_folder / "config.json") << "{\"condition\": \"H1\", \"seed\": 0}\n";
  const auto before = tooluse::test_tree::tree_snapshot(dir_);
  EXPECT_TRUE(refused(run(movement + user.string()), "holds 'notes.txt', which is not a frame"));
  EXPECT_TRUE(refused(run(movement + lookalike.string()),
                      "holds 'frame_0003.png', which is not a frame"));
  EXPECT_TRUE(refused(run(movement + (run_folder / "frames").string()),
                      "lies inside the run folder"));
  EXPECT_EQ(tooluse::test_tree::tree_snapshot(dir_), before);
}

TEST_F(RenderCommandTest, FramesReplaceAnEarlierSequenceWhole) {
  const std::string movement = std::string("--motor ") + kMovement + " --size 32x32 --frames ";
  const fs::path frames = dir_ / "frames";
  ASSERT_EQ(run(movement + frames.string()).status, 0);
  EXPECT_TRUE(has_render_text_chunk(frames / "frame_0000.png"));
  // A frame of a longer movement (a profile with more steps), left from before.
  fs::copy_file(frames / "frame_0049.png", frames / "frame_0077.png");
  const RunResult r = run(movement + frames.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> names = entries(frames);
  ASSERT_EQ(names.size(), 50u) << "one movement's frames, no temporaries";
  EXPECT_EQ(names.back(), "frame_0049.png");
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
