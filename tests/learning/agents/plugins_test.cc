// Plug-in models and interests (learning/agents/plugins.h) in trials the
// library runs.
#include "learning/agents/plugins.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>

#include "core/error.h"
#include "learning/evaluation/competence_evaluation.h"
#include "learning/experiment/experiment.h"
#include "learning/experiment/trial.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

// The built-in model's rule without noise: the input of the nearest stored
// output, the oldest of equals; distances summed in dimension order.
class NearestInput final : public PluginModel {
 public:
  void update(std::span<const double> x, std::span<const double> y) override {
    xs.emplace_back(x.begin(), x.end());
    ys.emplace_back(y.begin(), y.end());
  }
  void infer(std::span<const double> goal, std::vector<double>& x) override {
    ++asked;
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ys.size(); ++i) {
      double d = 0;
      for (std::size_t j = 0; j < goal.size(); ++j) d += (ys[i][j] - goal[j]) * (ys[i][j] - goal[j]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    x = xs[best];
  }
  std::string description() const override { return "test.NearestInput"; }
  std::vector<std::vector<double>> xs, ys;
  int asked = 0;
};

// An interest that is 1 for one module only, and counts its updates.
class Fixed final : public PluginInterest {
 public:
  explicit Fixed(double v) : value(v) {}
  void update(std::span<const double> goal, std::span<const double>) override {
    ++updates;
    last_goal.assign(goal.begin(), goal.end());
  }
  double interest() override { return value; }
  std::string description() const override { return "test.Fixed"; }
  double value;
  int updates = 0;
  std::vector<double> last_goal;
};

TrialConfig config(const std::string& condition, std::int64_t n) {
  TrialConfig c;
  c.condition = condition;
  c.iterations = n;
  c.seed = 3;
  c.measure_every = 500;
  c.rules.neighbour_ties = "oldest";
  return c;
}

fs::path fresh(const std::string& name) {
  fs::path p = fs::path(::testing::TempDir()) / ("plugins_test_" + name);
  fs::remove_all(p);
  return p;
}

std::string file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(Plugins, TheBuiltInRuleAsAPlugInGivesTheBuiltInTables) {
  for (const char* module : {"mod2", "mod5"}) {
    const fs::path a = fresh(std::string("plugged_") + module), b = fresh(std::string("builtin_") + module);
    auto model = std::make_shared<NearestInput>();
    RunOptions oa;
    oa.trial = config("H1", 3000);
    oa.trial.plugins.models[module] = model;
    oa.out = a;
    run_experiment(oa);
    RunOptions ob;
    ob.trial = config("H1", 3000);
    ob.out = b;
    run_experiment(ob);
    EXPECT_GT(model->asked, 10) << module;  // the plug-in answered, not the store
    for (const char* f : {"exploration.csv", "behaviours.csv", "interests.csv", "babbling.csv",
                          "tool_choices.csv", "sphere_positions.csv"}) {
      EXPECT_EQ(file(a / f), file(b / f)) << module << " " << f;
    }
    // config.json says what stood for the module; the condition is another.
    const auto ca = nlohmann::json::parse(file(a / "config.json"));
    const auto cb = nlohmann::json::parse(file(b / "config.json"));
    EXPECT_EQ(ca["plugins"]["models"][module], "test.NearestInput");
    EXPECT_FALSE(cb.contains("plugins"));
    EXPECT_NE(ca["condition_fingerprint"], cb["condition_fingerprint"]);
  }
}

TEST(Plugins, APlugInInterestIsWhatTheModuleChoiceReads) {
  TrialConfig c = config("H1", 2000);
  std::map<std::string, std::shared_ptr<Fixed>> fixed;
  for (const char* m : {"mod1", "mod2", "mod3", "mod4", "mod5", "mod6"}) {
    fixed[m] = std::make_shared<Fixed>(std::string(m) == "mod3" ? 1.0 : 0.0);
    c.plugins.interests[m] = fixed[m];
  }
  Trial t(c);
  int mod3 = 0, main = 0;
  while (!t.finished()) {
    t.step();
    const IterationRecord& r = t.last();
    if (r.bootstrap) continue;
    ++main;
    if (r.production.babbling == 2) {
      ++mod3;
      EXPECT_EQ(fixed["mod3"]->last_goal, r.production.goal);
    }
  }
  // epsilon-prop, epsilon 0.1: mod3 with probability 0.9 + 0.1 / 6.
  EXPECT_NEAR(double(mod3) / main, 0.9 + 0.1 / 6, 0.03);
  EXPECT_EQ(fixed["mod3"]->updates, mod3);
  std::vector<double> interests;
  t.agent().interests(interests);
  EXPECT_EQ(interests[2], 1.0);
}

TEST(Plugins, AResumedRunReplaysItsLogIntoTheNewPlugIn) {
  const fs::path a = fresh("resumed"), b = fresh("whole");
  auto first = std::make_shared<NearestInput>();
  RunOptions o;
  o.trial = config("H1", 1500);
  o.trial.plugins.models["mod2"] = first;
  o.checkpoint_every = 500;
  o.out = a;
  o.stop_after = 1200;
  run_experiment(o);
  auto second = std::make_shared<NearestInput>();
  o.trial.plugins.models["mod2"] = second;
  o.stop_after = 0;
  o.resume = true;
  run_experiment(o);
  RunOptions w = o;
  w.resume = false;
  w.out = b;
  w.trial.plugins.models["mod2"] = std::make_shared<NearestInput>();
  run_experiment(w);
  for (const char* f : {"exploration.csv", "babbling.csv", "interests.csv", "config.json"}) {
    EXPECT_EQ(file(a / f), file(b / f)) << f;
  }
}

std::string error_of(const TrialConfig& c) {
  try {
    Trial t(c);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Plugins, APlugInMustNameAModuleThatCanTakeIt) {
  TrialConfig c = config("H1", 100);
  c.plugins.models["mod9"] = std::make_shared<NearestInput>();
  EXPECT_EQ(error_of(c),
            "models: condition 'H1' has no module 'mod9' (its modules: mod1, mod2, mod3, mod4, "
            "mod5, mod6)");
  c = config("H0-MB", 100);
  c.plugins.models["flat"] = std::make_shared<NearestInput>();
  EXPECT_NE(error_of(c).find("babbles motor commands and asks no model"), std::string::npos);
  c = config("H0-GB", 100);
  c.plugins.interests["flat"] = std::make_shared<Fixed>(1);
  EXPECT_NE(error_of(c).find("is flat: no module choice reads an interest"), std::string::npos);
  c = config("F-LWLR", 100);
  c.profile = "iros2016";
  c.plugins.models["flat"] = std::make_shared<NearestInput>();
  EXPECT_NE(error_of(c).find("learns with model = \"lwlr\""), std::string::npos) << error_of(c);
  c = config("H0-GB", 100);
  c.plugins.models["flat"] = std::make_shared<NearestInput>();
  Trial t(c);
  EvaluationPlan plan;
  plan.at = {0};
  try {
    t.evaluate(plan);
    FAIL() << "the exploit rule on a plug-in model";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("use --answer dataset"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tooluse::learning
