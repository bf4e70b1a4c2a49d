#include "sim/scene_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/dmp.h"
#include "sim/environment.h"

namespace tooluse::sim {
namespace {

std::vector<double> uniform_motor(std::mt19937_64& g, int dims) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> m(dims);
  for (double& v : m) v = u(g);
  return m;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The scene engine is the classic analytic engine's rules for any scene: on
// the classic scene, bit for bit the same sensory vector and final state,
// movement for movement (the classic engine is then only its fast path).
// The counts show that the movements grasp sticks and move the sphere.
void expect_classic_equal(const char* profile_name, int movements) {
  SCOPED_TRACE(profile_name);
  const auto profile = load_profile(profile_name);
  Environment classic(profile, EngineKind::analytic);
  ASSERT_TRUE(profile->scene.classic);
  SceneEngine scene(profile->scene, profile->environment.dmp.steps);
  const Dmp dmp(profile->environment.dmp);
  std::mt19937_64 g(11);
  Outcome a, b;
  std::vector<double> flat;
  int held = 0, sphere_moved = 0, differing = 0;
  for (int n = 0; n < movements; ++n) {
    const std::vector<double> m = uniform_motor(g, classic.motor_dims());
    classic.execute(m, false, a);
    dmp.rollout_flat(m, flat);
    scene.run(flat, false, b);
    ASSERT_EQ(a.sensory.size(), b.sensory.size());
    bool same = true;
    for (std::size_t i = 0; i < a.sensory.size(); ++i) same = same && same_bits(a.sensory[i], b.sensory[i]);
    const auto f = final_state_columns(a.final);
    ASSERT_EQ(b.final_columns.size(), f.size());
    for (std::size_t i = 0; i < f.size(); ++i) same = same && same_bits(f[i], b.final_columns[i]);
    if (!same && ++differing <= 3) ADD_FAILURE() << "movement " << n << " differs";
    held += a.final.held != 0;
    sphere_moved += distance(a.final.sphere, profile->environment.sphere.rest) > 0;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(held, 10);
  EXPECT_GT(sphere_moved, 2);
}

TEST(SceneEngine, IsTheClassicEngineBitForBitOnTheClassicScenes) {
  expect_classic_equal("cogsci2016", 40000);
  expect_classic_equal("paper", 40000);
}

// The rest of the classic frames, and the classic layout from the scene.
TEST(SceneEngine, TheClassicSceneHasTheClassicLayout) {
  const auto profile = load_profile("paper");
  const SensoryLayout scene(profile->scene);
  const SensoryLayout classic(profile->environment);
  EXPECT_EQ(scene.column_names(), classic.column_names());
  ASSERT_EQ(scene.spaces().size(), 5u);
  EXPECT_EQ(scene.spaces()[3].name, "object");
  EXPECT_EQ(scene.spaces()[3].offset, 21);
  EXPECT_EQ(scene.spaces()[4].name, "boxes");
  const auto names = scene_final_column_names(profile->scene);
  const auto& classic_names = final_state_column_names();
  EXPECT_EQ(names, std::vector<std::string>(classic_names.begin(), classic_names.end()));
}

struct Iros : ::testing::Test {
  std::shared_ptr<const Profile> profile = load_profile("iros2016");
  Environment env{profile, EngineKind::analytic};
};

TEST_F(Iros, HasTheAuthorsVectorAndSpaces) {
  EXPECT_FALSE(profile->scene.classic);
  EXPECT_EQ(env.motor_dims(), 12);
  EXPECT_EQ(env.layout().dims(), 93);
  const auto& names = env.layout().column_names();
  EXPECT_EQ(names[0], "hand_x_15");
  EXPECT_EQ(names[8], "gripper_49");
  EXPECT_EQ(names[23], "magnetic1_x_49");  // the authors' s_o1 = [23, 26]
  EXPECT_EQ(names[26], "magnetic1_y_49");
  EXPECT_EQ(names[41], "scratch1_x_49");   // s_o4 = [41, 44]
  EXPECT_EQ(names[44], "scratch1_y_49");
  EXPECT_EQ(names[92], "static4_y_49");
  std::vector<std::string> spaces;
  for (const Space& s : env.layout().spaces()) spaces.push_back(s.name);
  EXPECT_EQ(spaces, (std::vector<std::string>{"hand", "stick1", "stick2", "magnetic1", "magnetic2",
                                              "magnetic3", "scratch1", "scratch2", "scratch3",
                                              "cat", "dog", "static1", "static2", "static3",
                                              "static4"}));
  EXPECT_EQ(env.final_column_names().size(), 2u + 4 + 24 + 1);
  EXPECT_THROW(Environment(profile, EngineKind::box2d, ContactMode::physical), core::InputError);
}

// The rest vector: the sticks' far ends and the objects where the authors'
// code has them ("DEFAULT S" in their environment.py).
TEST_F(Iros, AMovementThatTouchesNothingLeavesEverythingButTheAnimalsAtRest) {
  const Outcome o = env.execute(std::vector<double>(12, 0.0));
  auto at = [&](const std::string& column) {
    const auto& n = env.layout().column_names();
    return o.sensory[std::find(n.begin(), n.end(), column) - n.begin()];
  };
  EXPECT_NEAR(at("stick1_x_15"), -1.10355339, 1e-8);
  EXPECT_NEAR(at("stick1_y_49"), 0.60355339, 1e-8);
  EXPECT_NEAR(at("stick2_x_32"), 1.10355339, 1e-8);
  EXPECT_DOUBLE_EQ(at("magnetic1_x_49"), -0.3);
  EXPECT_DOUBLE_EQ(at("scratch3_y_15"), 1.5);
  EXPECT_DOUBLE_EQ(at("static4_x_32"), 0.7);
  EXPECT_NE(at("cat_x_49"), -0.1);  // it walked
  EXPECT_NEAR(at("cat_x_49"), -0.1, 0.2);
}

// The iros2016 scene gives the authors' environment's vectors (their code,
// run on movements chosen to grasp each stick and move each object, with no
// perturbation and each of their three): every column but the distractors'
// to 1e-9 (docs/scenes.md §4 has the full check, 100 000 movements and more).
TEST(Iros2016, GivesTheAuthorsVectorsWithAndWithoutTheirPerturbations) {
  std::ifstream in(std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/iros2016/authors_movements.csv");
  ASSERT_TRUE(in) << "fixture";
  const std::string text = [] {
    std::ifstream f(assets_dir() + "/profiles/iros2016.toml");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }();
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return std::make_unique<Environment>(
        parse_profile(core::TableReader::parse_text(t, "iros2016.toml"), "iros2016.toml", "v"),
        EngineKind::analytic);
  };
  std::map<std::string, std::unique_ptr<Environment>> envs;
  envs["none"] = std::make_unique<Environment>(load_profile("iros2016"), EngineKind::analytic);
  envs["BrokenTool1"] = variant("# bend = [0.5, 0.5]", "bend = [0.5, 0.5]");
  envs["BrokenMotor"] = variant("# fixed_joints = [3]", "fixed_joints = [3]");
  envs["ShiftedMotor"] = variant("# joint_offsets = [-0.3, 0, 0]", "joint_offsets = [-0.3, 0, 0]");
  const auto& names = envs["none"]->layout().column_names();
  std::map<std::string, int> rows;
  int moved = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("variant", 0) == 0) continue;
    std::stringstream fields(line);
    std::string v, x;
    std::getline(fields, v, ',');
    std::vector<double> values;
    while (std::getline(fields, x, ',')) values.push_back(std::stod(x));
    ASSERT_EQ(values.size(), 12u + 93u);
    ASSERT_TRUE(envs.count(v)) << v;
    const Outcome o = envs[v]->execute(std::span<const double>(values.data(), 12));
    for (int j = 0; j < 93; ++j) {
      if (names[j].rfind("cat_", 0) == 0 || names[j].rfind("dog_", 0) == 0) continue;
      EXPECT_NEAR(o.sensory[j], values[12 + j], 1e-9) << v << " row " << rows[v] << " " << names[j];
    }
    moved += o.sensory[23] != -0.3 || o.sensory[41] != 0.3;  // magnetic1_x_49, scratch1_x_49
    ++rows[v];
  }
  EXPECT_EQ(rows["none"], 40);
  EXPECT_EQ(rows["BrokenTool1"], 8);
  EXPECT_EQ(rows["BrokenMotor"], 8);
  EXPECT_EQ(rows["ShiftedMotor"], 8);
  EXPECT_GT(moved, 30);
}

// The distractors' walk: seeded (the same seed, the same walk), resumable
// from a saved state, and of the distribution of the authors' (N(0, sigma^2)
// a step from the rest: after k steps a spread of sigma sqrt(k)).
TEST_F(Iros, TheWalkIsSeededResumableAndOfItsDistribution) {
  const std::vector<double> m(12, 0.0);
  env.seed(5);
  const auto first = env.execute(m).sensory;
  const std::string state = env.random_state();
  const auto second = env.execute(m).sensory;
  env.seed(5);
  EXPECT_EQ(env.execute(m).sensory, first);
  env.set_random_state(state);
  EXPECT_EQ(env.execute(m).sensory, second);
  EXPECT_NE(first, second);
  EXPECT_THROW(env.set_random_state("not a state"), core::InputError);

  const auto& names = env.layout().column_names();
  const int column = static_cast<int>(std::find(names.begin(), names.end(), "dog_y_49") - names.begin());
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double d = env.execute(m).sensory[column] - 1.1;
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double expected = 0.01 * std::sqrt(50.0);  // step 49 is the 50th
  EXPECT_NEAR(mean, 0.0, 4 * expected / std::sqrt(n));
  EXPECT_NEAR(sd, expected, 0.03 * expected);
}

std::shared_ptr<const Profile> scene_from(const std::string& text);

// A walk with a box stays in it, and reaches its walls (a box a third of the
// walk's spread wide, so that nearly every walk is stopped by it).
TEST(SceneEngine, AWalkInABoxStaysInIt) {
  std::ifstream f(assets_dir() + "/examples/scenes/seven-links.toml");
  std::stringstream text;
  text << f.rdbuf();
  std::string t = text.str();
  const std::string from = "walk_box = [[-0.5, 0.5], [1.0, 1.5]]";
  ASSERT_NE(t.find(from), std::string::npos);
  t.replace(t.find(from), from.size(), "walk_box = [[-0.05, 0.05], [1.25, 1.35]]");
  Environment env(parse_profile(core::TableReader::parse_text(t, "seven.toml"), "seven.toml", "s"),
                  EngineKind::analytic);
  const auto& names = env.final_column_names();
  const auto x = std::find(names.begin(), names.end(), "final_fly_x") - names.begin();
  double lo = 1e9, hi = -1e9;
  for (int n = 0; n < 300; ++n) {
    const Outcome o = env.execute(std::vector<double>(24, 0.0));
    lo = std::min(lo, o.final_columns[x]);
    hi = std::max(hi, o.final_columns[x]);
  }
  EXPECT_DOUBLE_EQ(lo, -0.05);
  EXPECT_DOUBLE_EQ(hi, 0.05);
}

std::shared_ptr<const Profile> scene_from(const std::string& text) {
  return parse_profile(core::TableReader::parse_text(text, "scene.toml"), "scene.toml", "scene");
}

const char* kDmp = R"(
[environment.dmp]
basis_per_dof = 2
weight_scale = 500.0
goal_in_motor = true
alpha_y = 25.0
beta_y = 6.25
alpha_x = 1.0
tau = 1.0
dt = 0.04
steps = 50
[learning]
)";

// A 7-link arm with three sticks and an object that two kinds of end move.
TEST(SceneEngine, RunsAnArmOfAnyLengthAndAnObjectOfTwoKinds) {
  const auto p = scene_from(std::string(kDmp) + R"(
[environment.arm]
base = [0.0, 0.0]
base_angle = 0.5
link_lengths = [0.2, 0.2, 0.15, 0.15, 0.1, 0.1, 0.1]
grasp_tolerance = 0.05
[[environment.sticks]]
end = "hook"
length = 0.4
handle = [-0.6, 0.3]
angle = 0.75
[[environment.sticks]]
end = "magnetic"
length = 0.4
handle = [0.6, 0.3]
angle = 0.25
[[environment.sticks]]
end = "magnetic"
length = 0.3
handle = [0.0, 1.1]
angle = 0.5
[[environment.objects]]
name = "ball"
rest = [0.0, 1.3]
moved_by = ["hook", "magnetic"]
catch_radius = 0.05
[environment.sensory]
sample_steps = [49]
hand = [-1.5, 1.5]
gripper = [-1.0, 1.0]
stick_x = [-2.0, 2.0]
stick_y = [-2.0, 2.0]
object = [-2.0, 2.0]
)");
  Environment env(p, EngineKind::analytic);
  EXPECT_EQ(env.motor_dims(), 8 * 3);
  EXPECT_EQ(env.layout().dims(), 3 + 2 * 3 + 2);
  const Outcome o = env.execute(std::vector<double>(24, 0.0), true);
  ASSERT_EQ(o.frames.size(), 51u);
  EXPECT_EQ(o.frames[0].arm.size(), 8u);
  EXPECT_NEAR(o.frames[50].arm.back().y, 1.0, 1e-12);  // straight up: the links' sum
  // The third stick's end sits 0.1 from the ball: within no catch radius.
  EXPECT_DOUBLE_EQ(o.final_columns[2 + 6 + 1], 1.3);
}

// A fixed joint's command is 0; an offset shifts a joint's command before
// the clip; a bent stick's end turns at the bend (the authors' three
// perturbations).
TEST(SceneEngine, ThePerturbationsDoWhatTheySay) {
  const std::string arm = R"(
[environment.arm]
base = [0.0, 0.0]
base_angle = 0.5
link_lengths = [0.5, 0.3, 0.2]
grasp_tolerance = 0.03
)";
  const std::string rest = R"(
[[environment.sticks]]
length = 0.5
handle = [-0.75, 0.25]
angle = 0.75
bend = [0.5, 0.5]
[environment.sensory]
sample_steps = [49]
sampled = ["hand", "sticks"]
hand = [-1.5, 1.5]
stick_x = [-2.0, 2.0]
stick_y = [-2.0, 2.0]
)";
  std::vector<double> m(12, 0.0);
  m[8] = 0.4, m[9] = 0.3, m[10] = 0.6;  // the joints' goals
  Environment plain(scene_from(kDmp + arm + rest), EngineKind::analytic);
  Environment fixed(scene_from(kDmp + arm + "fixed_joints = [3]\n" + rest), EngineKind::analytic);
  Environment shifted(scene_from(kDmp + arm + "joint_offsets = [-0.3, 0.0, 0.0]\n" + rest),
                      EngineKind::analytic);
  const auto hand = [](const Outcome& o) { return Vec2{o.final_columns[0], o.final_columns[1]}; };
  const auto commands = plain.commands(m).back();
  auto arm_at = [](double q1, double q2, double q3) {
    ArmDef a;
    return arm_pose(a, {q1, q2, q3}).hand();
  };
  const Vec2 p = hand(plain.execute(m)), f = hand(fixed.execute(m)), s = hand(shifted.execute(m));
  EXPECT_NEAR(distance(p, arm_at(commands[0], commands[1], commands[2])), 0, 1e-12);
  EXPECT_NEAR(distance(f, arm_at(commands[0], commands[1], 0.0)), 0, 1e-12);
  EXPECT_NEAR(distance(s, arm_at(std::max(-1.0, commands[0] - 0.3), commands[1], commands[2])), 0,
              1e-12);
  // At rest the bent stick: 0.25 along 0.75 pi, then 0.25 along 1.25 pi.
  const Outcome o = plain.execute(m);
  const double a = 0.75 * M_PI, b = 1.25 * M_PI;
  EXPECT_NEAR(o.final_columns[2], -0.75 + 0.25 * std::cos(a) + 0.25 * std::cos(b), 1e-12);
  EXPECT_NEAR(o.final_columns[3], 0.25 + 0.25 * std::sin(a) + 0.25 * std::sin(b), 1e-12);
}

}  // namespace
}  // namespace tooluse::sim
