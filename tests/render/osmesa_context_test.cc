// libOSMesa is opened when the first context is made, not when a program
// starts (render/gl_api.h): processes that never render do not map Mesa and
// LLVM. Each test runs in a process of its own (gtest_discover_tests).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "render/gl_context.h"

namespace tooluse::render {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool mapped(const std::string& library) {
  return read_file("/proc/self/maps").find(library) != std::string::npos;
}

TEST(OsmesaContext, LibraryIsLoadedWhenTheFirstContextIsMade) {
  EXPECT_FALSE(mapped("libOSMesa")) << "a program linked against libOSMesa loads it at start-up";
  EXPECT_FALSE(mapped("libLLVM"));
  auto context = create_osmesa_context();
  EXPECT_TRUE(mapped("libOSMesa"));
  EXPECT_EQ(context->description().rfind("OSMesa ", 0), 0u) << context->description();
  const GlApi& gl = context->gl();
#define TOOLUSE_GL_CHECK(name) EXPECT_NE(gl.name, nullptr) << "gl" #name;
  TOOLUSE_GL_FUNCTIONS(TOOLUSE_GL_CHECK)
#undef TOOLUSE_GL_CHECK
  // The entry points work: a fresh context has no error pending.
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// What the dynamic linker loads for a `tooluse` command line (LD_DEBUG=files
// writes each library it opens, dlopen included, to stderr).
std::string libraries_loaded(const std::string& args) {
  const fs::path err = fs::path(testing::TempDir()) /
                       ("ld_debug_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = "LD_DEBUG=files " + std::string(TOOLUSE_BIN) + " " + args +
                          " >/dev/null 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd << "\n" << read_file(err);
  std::string text = read_file(err);
  fs::remove(err);
  return text;
}

TEST(OsmesaContext, CommandsThatDoNotRenderDoNotLoadIt) {
  const std::string executed = libraries_loaded(
      "execute --input " + std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/tool_movements_paper.csv");
  EXPECT_NE(executed.find("libbox2d"), std::string::npos) << "LD_DEBUG gave no list:\n"
                                                          << executed;
  EXPECT_EQ(executed.find("libOSMesa"), std::string::npos);
  const fs::path png = fs::path(testing::TempDir()) /
                       ("osmesa_loaded_" + std::to_string(::getpid()) + ".png");
  const std::string rendered = libraries_loaded(
      "render --motor 0,0,0,0,0,0,0,0,0,0,0,0 --size 64x64 --output " + png.string());
  EXPECT_NE(rendered.find("libOSMesa"), std::string::npos);
  fs::remove(png);
}

}  // namespace
}  // namespace tooluse::render
