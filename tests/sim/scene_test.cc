#include "sim/scene.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/environment.h"

namespace tooluse::sim {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::shared_ptr<const Profile> parse(const std::string& text) {
  return parse_profile(core::TableReader::parse_text(text, "scene.toml"), "scene.toml", "scene");
}

// The error a scene text gives (empty: none).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

// The iros2016 profile's text with `from` replaced by `to` (once).
std::string iros_with(const std::string& from, const std::string& to) {
  std::string text = slurp(assets_dir() + "/profiles/iros2016.toml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The paper scene written with the format's elements is the paper profile,
// bit for bit, movement for movement, though another engine runs it.
TEST(Scene, ThePaperSceneAsElementsIsThePaperProfile) {
  const auto elements = load_profile(assets_dir() + "/examples/scenes/paper-elements.toml");
  ASSERT_FALSE(elements->scene.classic);
  Environment a(load_profile("paper"), EngineKind::analytic);
  Environment b(elements, EngineKind::analytic);
  EXPECT_EQ(a.layout().column_names(), b.layout().column_names());
  EXPECT_EQ(a.final_column_names(), b.final_column_names());
  ASSERT_EQ(a.layout().spaces().size(), b.layout().spaces().size());
  for (std::size_t i = 0; i < a.layout().spaces().size(); ++i) {
    EXPECT_EQ(a.layout().spaces()[i].name, b.layout().spaces()[i].name);
  }
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Outcome oa, ob;
  for (int n = 0; n < 20000; ++n) {
    std::vector<double> m(a.motor_dims());
    for (double& v : m) v = u(g);
    a.execute(m, false, oa);
    b.execute(m, false, ob);
    ASSERT_EQ(0, std::memcmp(oa.sensory.data(), ob.sensory.data(), oa.sensory.size() * 8))
        << "movement " << n;
    ASSERT_EQ(a.final_columns(oa), b.final_columns(ob)) << "movement " << n;
  }
}

// Every mistake is named at its file, line and key.
TEST(Scene, BadElementsAreFileLineKeyErrors) {
  EXPECT_EQ(error_of(iros_with("moved_by = \"scratch\"\ncatch_radius = 0.03",
                               "moved_by = \"hook\"\ncatch_radius = 0.03")),
            "scene.toml:67: environment.objects[3].moved_by: no stick has an end of kind 'hook' "
            "(kinds: any, magnetic, scratch)");
  EXPECT_NE(error_of(iros_with("name = \"dog\"", "name = \"cat\"")).find("'cat' names two elements"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("name = \"dog\"", "name = \"hand\"")).find("'hand' is reserved"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("name = \"dog\"", "name = \"Dog\"")).find("is not a name"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("walk_sigma = 0.01\nshape = \"disc\"\n\n[[environment.objects]]\nname = \"dog\"",
                               "walk_sigma = 0.01\nshape = \"disc\"\n\n[[environment.objects]]\nname = \"dog\"\nmoved_by = \"any\"\ncatch_radius = 0.1"))
                .find("an object that walks is moved by no stick"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("# fixed_joints = [3]", "fixed_joints = [4]"))
                .find("environment.arm.fixed_joints: joint 4 is not one of 1..3"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("walk_sigma = 0.01", "walk_sigma = 0.01\nwalk_box = [[0.0, 1.0], [1.0, 2.0]]"))
                .find("walk_box: the rest must lie inside it"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("catch_radius = 0.03", "catch_radius = 0.03\nwalk_box = [[0.0, 1.0], [1.0, 2.0]]"))
                .find("only an object with walk_sigma > 0 walks"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("shape = \"disc\"", "shape = \"star\"")).find("'star' is not a shape"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("catch_radius = 0.03", "catch_radius = -1")).find("catch_radius"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("walk_sigma = 0.01", "walk_sigm = 0.01"))
                .find("did you mean 'walk_sigma'"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("sampled = [\"hand\", \"gripper\", \"sticks\", \"objects\"]",
                               "sampled = [\"hand\", \"tail\"]"))
                .find("'tail' is not one of: hand, gripper, sticks, objects"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("sample_steps = [15, 32, 49]", "sample_steps = [15, 32, 50]"))
                .find("step 50 is outside 0..49"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("# bend = [0.5, 0.5]", "bend = [1.5, 0.5]")).find("environment.sticks[0].bend"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("object = [-1.5, 1.5]", "object = [1.5, -1.5]")).find("min < max"),
            std::string::npos);
  EXPECT_NE(error_of(iros_with("[environment.sensory]", "[environment.boxes]\nobject = \"ghost\"\nside = 0.2\ndistance_cap = 0.3\ncentres = [[0.0, 1.0]]\n\n[environment.sensory]"))
                .find("no object is named 'ghost'"),
            std::string::npos);
}

}  // namespace
}  // namespace tooluse::sim
