#include "render/style.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace tooluse::render {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The default style with `from` replaced by `to`, written to a temporary file.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = read_all(default_style_path());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const auto path = std::filesystem::path(testing::TempDir()) /
                    ("style_variant_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    load_style(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Style, DefaultLoads) {
  const Style s = load_style(default_style_path());
  EXPECT_LT(s.default_view.xmin, -1.5);  // every box (centres at +-1.4, side 0.2) is visible
  EXPECT_GT(s.default_view.xmax, 1.5);
  EXPECT_LT(s.default_view.ymin, -0.1);
  EXPECT_GT(s.default_view.ymax, 1.5);
  EXPECT_GT(s.antialias, 0);
  EXPECT_LE(s.snapshot.oldest_alpha, s.snapshot.newest_alpha);
  // The sphere is yellow: red and green high, blue low.
  EXPECT_GT(s.colours.sphere.r, 0.8f);
  EXPECT_GT(s.colours.sphere.g, 0.6f);
  EXPECT_LT(s.colours.sphere.b, 0.3f);
}

TEST(Style, ParsesColours) {
  EXPECT_EQ(parse_colour("#ff0080"), (Rgba{1, 0, 128 / 255.0f, 1}));
  EXPECT_EQ(parse_colour("#FFFFFF00"), (Rgba{1, 1, 1, 0}));
  EXPECT_FALSE(parse_colour("ff0080"));
  EXPECT_FALSE(parse_colour("#ff008"));
  EXPECT_FALSE(parse_colour("#gg0080"));
  EXPECT_FALSE(parse_colour("red"));
}

TEST(Style, UnknownKeyIsAnErrorWithFileAndLine) {
  const std::string path = variant("[sizes]\n", "[sizes]\nsphere_radius = 0.1\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("sizes.sphere_radius: unknown key"), std::string::npos) << e;
}

TEST(Style, MissingKeyIsAnError) {
  const std::string e = error_of(variant("caption = \"#", "captions = \"#"));
  EXPECT_NE(e.find("missing key 'caption'"), std::string::npos) << e;
}

TEST(Style, BadValuesAreErrors) {
  EXPECT_NE(error_of(variant("sphere = \"#f6c90e\"", "sphere = \"yellow\"")).find("colours.sphere"),
            std::string::npos);
  EXPECT_NE(error_of(variant("antialias = 1.0", "antialias = 9")).find("0..4"), std::string::npos);
  EXPECT_NE(error_of(variant("grid_spacing = 0.5", "grid_spacing = -0.5")).find("> 0"),
            std::string::npos);
  EXPECT_NE(error_of(variant("oldest_alpha = 0.12", "oldest_alpha = 0.9")).find("fainter"),
            std::string::npos);
  EXPECT_NE(
      error_of(variant("default = [-1.62, 1.62", "default = [1.62, -1.62")).find("xmin < xmax"),
      std::string::npos);
  EXPECT_NE(error_of(variant("DejaVuSans.ttf", "NoSuchFont.ttf")).find("no such font"),
            std::string::npos);
  // A name too long to look up (found by the style_toml fuzz target): the
  // same error, not an exception of the file system library.
  EXPECT_NE(error_of(variant("DejaVuSans.ttf", std::string(5000, 'O') + ".ttf"))
                .find("no such font file"),
            std::string::npos);
}

TEST(Style, MissingFileIsAnError) {
  EXPECT_THROW(load_style("/nonexistent/style.toml"), core::InputError);
}

}  // namespace
}  // namespace tooluse::render
