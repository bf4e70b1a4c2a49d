#include "render/png_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "render/png_reader.h"

namespace tooluse::render {
namespace {

namespace fs = std::filesystem;

Image gradient(int w, int h, bool bottom_up) {
  Image im{w, h, bottom_up, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Stored row r holds the picture's row y (from the top).
      const int r = bottom_up ? h - 1 - y : y;
      std::uint8_t* p = im.rgba.data() + (static_cast<std::size_t>(r) * w + x) * 4;
      p[0] = static_cast<std::uint8_t>(x);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = static_cast<std::uint8_t>(x ^ y);
      p[3] = 77;  // not written: the PNG is RGB
    }
  }
  return im;
}

// Per process: ctest runs tests in parallel.
fs::path temp(const std::string& name) {
  return fs::path(testing::TempDir()) / (std::to_string(::getpid()) + "_" + name);
}

TEST(Png, RoundTripsAndFlipsBottomUpRowsOnce) {
  for (bool bottom_up : {false, true}) {
    for (PngOptions options : {PngOptions{}, PngOptions{9, true, ""}, PngOptions{0, false, ""}}) {
      const Image im = gradient(37, 23, bottom_up);
      const fs::path path = temp("roundtrip.png");
      save_png(im, path, options);
      const Image back = read_png(path);
      fs::remove(path);  // nothing left behind in the temp folder
      ASSERT_EQ(back.width, 37);
      ASSERT_EQ(back.height, 23);
      EXPECT_FALSE(back.bottom_up);
      for (int y = 0; y < 23; ++y) {
        for (int x = 0; x < 37; ++x) {
          ASSERT_EQ(back.at(x, y), im.at(x, y)) << x << "," << y;
          ASSERT_EQ(back.at(x, y)[1], y) << "row 0 is the top row";
          ASSERT_EQ(back.row(y)[4 * x + 3], 255) << "opaque";
        }
      }
    }
  }
}

TEST(Png, TheSoftwareTextIsReadBackWithoutDecoding) {
  const fs::path path = temp("software.png");
  PngOptions named;
  named.software = "tooluse render";
  save_png(gradient(8, 8, false), path, named);
  EXPECT_EQ(png_software(path), "tooluse render");
  EXPECT_EQ(read_png(path).width, 8);
  save_png(gradient(8, 8, false), path);
  EXPECT_EQ(png_software(path), "") << "no chunk";
  std::ofstream(path) << "not a PNG";
  EXPECT_EQ(png_software(path), "");
  EXPECT_EQ(png_software(temp("missing.png")), "");
  fs::remove(path);
}

TEST(Png, UnwritablePathIsAnErrorAndLeavesNothing) {
  const fs::path dir = temp("no-such-dir");
  fs::remove_all(dir);
  EXPECT_THROW(save_png(gradient(8, 8, false), dir / "x.png"), core::InputError);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Png, AFailingStreamIsReportedNotLongjmpedThrough) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  try {
    write_png(gradient(16, 16, false), out, "stream");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write 'stream'"), std::string::npos) << e.what();
  }
}

TEST(Png, MalformedImagesAndFilesAreErrors) {
  Image bad{10, 10, false, std::vector<std::uint8_t>(10 * 10 * 3)};  // RGB-sized: malformed
  std::ostringstream out;
  EXPECT_THROW(write_png(bad, out, "bad"), core::InputError);
  const fs::path junk = temp("junk.png");
  std::ofstream(junk) << "not a png at all";
  EXPECT_THROW(read_png(junk), core::InputError);
  fs::remove(junk);
  EXPECT_THROW(read_png(temp("missing.png")), core::InputError);
}

}  // namespace
}  // namespace tooluse::render
