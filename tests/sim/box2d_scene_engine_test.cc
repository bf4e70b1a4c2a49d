#include "sim/box2d_scene_engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/environment.h"

namespace tooluse::sim {
namespace {

using Motor = std::vector<double>;

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f) << path;
  std::stringstream text;
  text << f.rdbuf();
  return text.str();
}

std::vector<Motor> motors_of(const std::string& path, int dims) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<Motor> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Motor m;
    double v;
    while (fields >> v) m.push_back(v);
    if (static_cast<int>(m.size()) == dims) rows.push_back(m);
  }
  return rows;
}

// The motor vectors of the authors' movements (tests/data/iros2016: a
// variant, 12 motor values, their 93 sensory values a line).
std::vector<Motor> authors_motors() {
  std::ifstream in(std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/iros2016/authors_movements.csv");
  EXPECT_TRUE(in) << "fixture";
  std::vector<Motor> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("variant", 0) == 0) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string variant;
    fields >> variant;
    Motor m(12);
    for (double& x : m) fields >> x;
    rows.push_back(m);
  }
  return rows;
}

std::vector<Motor> uniform_motors(int n, int dims, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Motor> m(n, Motor(dims));
  for (Motor& v : m)
    for (double& x : v) x = u(g);
  return m;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::shared_ptr<const Profile> profile_text(const std::string& text, const std::string& name) {
  return parse_profile(core::TableReader::parse_text(text, name), name, name);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kElements = assets_dir() + "/examples/scenes/paper-elements.toml";

// The paper scene written as elements runs on this engine; the paper
// profile on the classic Box2D engine. Bit for bit the same sensory vector
// and final state, in both contact modes, on the movements that grasp
// sticks and move the sphere (the tool data) and on uniform ones.
TEST(Box2dSceneEngine, IsTheClassicBox2dEngineOnTheClassicScene) {
  const auto classic_profile = load_profile("paper");
  const auto elements = load_profile(kElements);
  ASSERT_FALSE(elements->scene.classic);
  std::vector<Motor> motors =
      motors_of(std::string(TOOLUSE_TEST_DATA) + "/tool_movements_paper.csv", 12);
  ASSERT_GE(motors.size(), 300u);
  for (const Motor& m : uniform_motors(300, 12, 4)) motors.push_back(m);
  for (const ContactMode contact : {ContactMode::kinematic, ContactMode::physical}) {
    SCOPED_TRACE(std::string(to_string(contact)));
    Environment classic(classic_profile, EngineKind::box2d, contact);
    Environment scene(elements, EngineKind::box2d, contact);
    int differing = 0, held = 0, moved = 0;
    Outcome a, b;
    for (std::size_t n = 0; n < motors.size(); ++n) {
      classic.execute(motors[n], false, a);
      scene.execute(motors[n], false, b);
      const std::vector<double> fa = classic.final_columns(a);
      const std::vector<double> fb = scene.final_columns(b);
      bool same = a.sensory.size() == b.sensory.size() && fa.size() == fb.size();
      for (std::size_t i = 0; same && i < a.sensory.size(); ++i) same = same_bits(a.sensory[i], b.sensory[i]);
      for (std::size_t i = 0; same && i < fa.size(); ++i) same = same_bits(fa[i], fb[i]);
      if (!same && ++differing <= 3) ADD_FAILURE() << "movement " << n << " differs";
      held += a.final.held != 0;
      moved += distance(a.final.sphere, classic_profile->environment.sphere.rest) > 0;
    }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(held, 100);
    EXPECT_GT(moved, 50);
  }
}

// The iros2016 scene in kinematic contact: Box2D's motors track the
// analytic arm to a few micrometres, so on the authors' movements (chosen
// to grasp each stick and move each object) the same grasps and catches
// happen, bar the rare one at a threshold, and the vectors agree closely.
TEST(Box2dSceneEngine, KinematicContactAgreesWithTheAnalyticEngineOnIros2016) {
  const auto profile = load_profile("iros2016");
  Environment analytic(profile, EngineKind::analytic);
  Environment box2d(profile, EngineKind::box2d);
  EXPECT_EQ(box2d.contact(), ContactMode::kinematic);
  const std::vector<Motor> motors = authors_motors();
  ASSERT_GE(motors.size(), 60u);
  const auto& names = analytic.final_column_names();
  const auto column = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t held = column("held"), m1 = column("final_magnetic1_x"),
                    s1 = column("final_scratch1_x"), cat = column("final_cat_x");
  int events_differ = 0, grasps = 0, moves = 0;
  double worst_hand = 0;
  for (const Motor& m : motors) {
    analytic.seed(3);
    box2d.seed(3);  // the same walks: the animals agree too
    const Outcome a = analytic.execute(m), b = box2d.execute(m);
    const auto fa = analytic.final_columns(a), fb = box2d.final_columns(b);
    worst_hand = std::max(worst_hand, std::hypot(fa[0] - fb[0], fa[1] - fb[1]));
    const bool moved_a = fa[m1] != -0.3 || fa[s1] != 0.3, moved_b = fb[m1] != -0.3 || fb[s1] != 0.3;
    events_differ += (fa[held] != fb[held]) + (moved_a != moved_b);
    grasps += fa[held] != 0;
    moves += moved_a;
    EXPECT_EQ(fa[cat], fb[cat]);
  }
  std::cout << "[box2d scene] iros2016 kinematic vs analytic: " << motors.size() << " movements, "
            << grasps << " end holding a stick, " << moves << " move an object, " << events_differ
            << " events differ, final hand within " << worst_hand << "\n";
  // An event within the tracking error of its threshold may go either way:
  // at most 3 % of the 128.
  EXPECT_LT(worst_hand, 1e-4);
  EXPECT_LE(events_differ, 4);
  EXPECT_GT(grasps, 20);
  EXPECT_GT(moves, 10);
}

// Its draws are the scene's stream: seeded, saved and restored.
TEST(Box2dSceneEngine, TheWalksAreSeededAndResumable) {
  Environment env(load_profile("iros2016"), EngineKind::box2d);
  const Motor m(12, 0.0);
  env.seed(5);
  const auto first = env.execute(m).sensory;
  const std::string state = env.random_state();
  const auto second = env.execute(m).sensory;
  env.seed(5);
  EXPECT_EQ(env.execute(m).sensory, first);
  env.set_random_state(state);
  EXPECT_EQ(env.execute(m).sensory, second);
  EXPECT_NE(first, second);
}

// A 7-link arm, three sticks, an object two kinds of end move, a walk and a
// post: every element kind runs in kinematic contact, its frames recorded.
// On movements the analytic engine finds to end with a stick in the hand
// (uniform ones seldom do), Box2D's arm ends with the same stick.
TEST(Box2dSceneEngine, KinematicContactRunsEveryElementKind) {
  const auto profile = load_profile(assets_dir() + "/examples/scenes/seven-links.toml");
  Environment analytic(profile, EngineKind::analytic);
  Environment box2d(profile, EngineKind::box2d, ContactMode::kinematic);
  const Outcome rest = box2d.execute(Motor(24, 0.0), true);
  ASSERT_EQ(rest.frames.size(), 51u);
  EXPECT_EQ(rest.frames.front().arm.size(), 8u);
  std::vector<Motor> holding;
  for (const Motor& m : uniform_motors(40000, 24, 8)) {
    const auto f = analytic.final_columns(analytic.execute(m));
    if (f[f.size() - 2] != 0) holding.push_back(m);  // the column before the box: held
    if (holding.size() == 30) break;
  }
  ASSERT_EQ(holding.size(), 30u);
  int agree = 0, same_held = 0;
  double worst = 0;
  for (const Motor& m : holding) {
    const auto fa = analytic.final_columns(analytic.execute(m));
    const auto fb = box2d.final_columns(box2d.execute(m));
    const double e = std::hypot(fa[0] - fb[0], fa[1] - fb[1]);
    worst = std::max(worst, e);
    agree += e < 1e-3;
    same_held += fa[fa.size() - 2] == fb[fb.size() - 2];
  }
  std::cout << "[box2d scene] seven-links, 30 movements ending with a stick held: hand within "
            << "1e-3 of analytic in " << agree << " (worst " << worst << "), the same stick held in "
            << same_held << "\n";
  EXPECT_EQ(agree, 30);
  EXPECT_GE(same_held, 28);
}

// Physical contact where it means something: two discs that any held stick
// pushes (and that push each other), a distractor that walks and a post
// that stays, nothing caught. And a scene with a catch by kind, a square to
// push or a noisy stick is refused, naming the element, its key and line.
TEST(Box2dSceneEngine, PhysicalContactPushesDiscsAndRefusesTheRest) {
  std::string text = read_text(kElements);
  const std::string boxes = "[environment.boxes]";
  ASSERT_NE(text.find(boxes), std::string::npos);
  text.insert(text.find(boxes), R"([[environment.objects]]
name = "puck"
rest = [0.25, 1.05]
moved_by = "any"
catch_radius = 0.1
shape = "disc"

[[environment.objects]]
name = "fly"
rest = [0.0, 0.5]
walk_sigma = 0.01

[[environment.objects]]
name = "post"
rest = [0.0, 1.6]

)");
  const auto profile = profile_text(text, "discs.toml");
  Environment env(profile, EngineKind::box2d, ContactMode::physical);
  const auto& names = env.final_column_names();
  const auto column = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t sphere = column("final_sphere_x"), puck = column("final_puck_x"),
                    fly = column("final_fly_x"), post = column("final_post_x");
  const double radius = profile->environment.box2d.sphere_radius;
  int sphere_moved = 0, puck_moved = 0, fly_moved = 0;
  Outcome o;
  for (const Motor& m : motors_of(std::string(TOOLUSE_TEST_DATA) + "/tool_movements_paper.csv", 12)) {
    env.execute(m, false, o);
    const auto f = env.final_columns(o);
    sphere_moved += f[sphere] != 0.0 || f[sphere + 1] != 1.2;
    puck_moved += f[puck] != 0.25 || f[puck + 1] != 1.05;
    fly_moved += f[fly] != 0.0;
    EXPECT_EQ(f[post], 0.0);
    EXPECT_EQ(f[post + 1], 1.6);
    // Two discs never sink into each other (Box2D's slop is 5 mm).
    EXPECT_GT(std::hypot(f[sphere] - f[puck], f[sphere + 1] - f[puck + 1]), 2 * radius - 0.01);
  }
  std::cout << "[box2d scene] physical: sphere moved in " << sphere_moved << ", puck in "
            << puck_moved << ", fly in " << fly_moved << " movements\n";
  EXPECT_GT(sphere_moved, 20);
  EXPECT_GT(puck_moved, 20);
  EXPECT_GT(fly_moved, 300);

  // Refused: the iros2016 profile's magnetic objects; a noisy stick; a square.
  const std::string iros = error_of([] {
    Environment(load_profile("iros2016"), EngineKind::box2d, ContactMode::physical);
  });
  EXPECT_NE(iros.find("iros2016.toml:"), std::string::npos) << iros;
  EXPECT_NE(iros.find("environment.objects[0].moved_by: object 'magnetic1' is moved only by magnetic ends"),
            std::string::npos)
      << iros;
  std::string noisy = read_text(kElements);
  noisy.insert(noisy.find("angle = 0.25"), "angle_noise = 0.01\n");
  const std::string e_noise = error_of([&] {
    Environment(profile_text(noisy, "noisy.toml"), EngineKind::box2d, ContactMode::physical);
  });
  EXPECT_NE(e_noise.find("noisy.toml:"), std::string::npos) << e_noise;
  EXPECT_NE(e_noise.find("environment.sticks[1].angle_noise: stick 'stick2' has angle noise"),
            std::string::npos)
      << e_noise;
  EXPECT_NO_THROW(Environment(profile_text(noisy, "noisy.toml"), EngineKind::box2d));
  std::string square = read_text(kElements);
  square.replace(square.find("shape = \"disc\""), 14, "shape = \"square\"");
  const std::string e_square = error_of([&] {
    Environment(profile_text(square, "square.toml"), EngineKind::box2d, ContactMode::physical);
  });
  EXPECT_NE(e_square.find("environment.objects[0].shape: object 'sphere' is a square"),
            std::string::npos)
      << e_square;
  const std::string e_contact =
      error_of([] { Environment(load_profile("iros2016"), EngineKind::analytic, ContactMode::physical); });
  EXPECT_NE(e_contact.find("the analytic engine has no contact mode"), std::string::npos);
}

// A bent stick (the authors' "BrokenTool1") is carried with its bend in
// kinematic contact: its far end agrees with the analytic engine's.
TEST(Box2dSceneEngine, ABentStickIsCarriedWithItsBend) {
  std::string text = read_text(assets_dir() + "/profiles/iros2016.toml");
  const std::string bend = "# bend = [0.5, 0.5]";
  ASSERT_NE(text.find(bend), std::string::npos);
  text.replace(text.find(bend), bend.size(), "bend = [0.5, 0.5]");
  const auto profile = profile_text(text, "bent.toml");
  Environment analytic(profile, EngineKind::analytic), box2d(profile, EngineKind::box2d);
  const auto& names = analytic.final_column_names();
  const std::size_t end = static_cast<std::size_t>(
      std::find(names.begin(), names.end(), "final_stick1_x") - names.begin());
  int carried = 0;
  for (const Motor& m : authors_motors()) {
    const auto fa = analytic.final_columns(analytic.execute(m));
    const auto fb = box2d.final_columns(box2d.execute(m));
    if (fa[fa.size() - 1] != 1 || fb[fb.size() - 1] != 1) continue;  // stick 1 held at the end
    ++carried;
    EXPECT_LT(std::hypot(fa[end] - fb[end], fa[end + 1] - fb[end + 1]), 1e-4);
  }
  std::cout << "[box2d scene] bent stick 1 carried at the end of " << carried << " movements\n";
  EXPECT_GT(carried, 3);
}

// A long arm's last link is light: a carried mass that is not a tenth of
// it is refused, by key and line, or as the default when the profile has
// no [environment.box2d] (the shipped 7-link example sets its own).
TEST(Box2dSceneEngine, ALongArmAsksForALighterCarriedMass) {
  const std::string path = assets_dir() + "/examples/scenes/seven-links.toml";
  const std::string text = read_text(path);
  EXPECT_NO_THROW(Environment(load_profile(path), EngineKind::box2d));
  std::string heavy = text;
  heavy.replace(heavy.find("carried_mass = 1.0e-7"), 21, "carried_mass = 1.0e-5");
  const std::string e = error_of(
      [&] { Environment(profile_text(heavy, "heavy.toml"), EngineKind::box2d); });
  EXPECT_NE(e.find("heavy.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("environment.box2d.carried_mass: 1e-05 is not light beside the last of the "
                   "arm's 7 links (7.29e-06"),
            std::string::npos)
      << e;
  std::string none = text;
  none.erase(none.find("[environment.box2d]"), none.find("[learning]") - none.find("[environment.box2d]"));
  const std::string d =
      error_of([&] { Environment(profile_text(none, "none.toml"), EngineKind::box2d); });
  EXPECT_NE(d.find("none.toml: environment.box2d.carried_mass (the default, no "
                   "[environment.box2d] table): 1e-05"),
            std::string::npos)
      << d;
  EXPECT_NO_THROW(Environment(profile_text(none, "none.toml"), EngineKind::analytic));
}

// A noisy stick (the authors' noise option 1) is turned by the same draws
// in both engines (the scene's stream, in the same order): Box2D's stick
// ends where the analytic engine's does, and the hand where the motors put
// it (the stick, welded anew at each noisy angle, never pulls it back).
TEST(Box2dSceneEngine, ANoisyStickTakesTheSameDrawsAndLeavesTheHandAlone) {
  std::string text = read_text(assets_dir() + "/profiles/iros2016.toml");
  const std::string noise = "# angle_noise = 0.1";
  ASSERT_NE(text.find(noise), std::string::npos);
  text.replace(text.find(noise), noise.size(), "angle_noise = 0.1");
  const auto profile = profile_text(text, "noisy.toml");
  Environment analytic(profile, EngineKind::analytic), box2d(profile, EngineKind::box2d);
  const auto& names = analytic.final_column_names();
  const std::size_t end = static_cast<std::size_t>(
      std::find(names.begin(), names.end(), "final_stick1_x") - names.begin());
  int held = 0;
  double worst_hand = 0, worst_end = 0;
  for (const Motor& m : authors_motors()) {
    analytic.seed(2);
    box2d.seed(2);
    const auto fa = analytic.final_columns(analytic.execute(m));
    const auto fb = box2d.final_columns(box2d.execute(m));
    worst_hand = std::max(worst_hand, std::hypot(fa[0] - fb[0], fa[1] - fb[1]));
    if (fa.back() != 1 || fb.back() != 1) continue;  // stick 1 held at the end
    ++held;
    worst_end = std::max(worst_end, std::hypot(fa[end] - fb[end], fa[end + 1] - fb[end + 1]));
  }
  std::cout << "[box2d scene] noisy stick 1 held at the end of " << held
            << " movements: its end within " << worst_end << ", the hand within " << worst_hand
            << " of the analytic engine's\n";
  EXPECT_GT(held, 3);
  EXPECT_LT(worst_end, 1e-4);
  EXPECT_LT(worst_hand, 1e-4);
}

}  // namespace
}  // namespace tooluse::sim
