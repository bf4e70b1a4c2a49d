#include "learning/experiment/run_session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/error.h"
#include "sim/environment.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  fs::path p = fs::path(::testing::TempDir()) / ("run_session_test_" + name);
  fs::remove_all(p);
  return p;
}

RunOptions options(const fs::path& out, const std::string& condition, std::int64_t n,
                   const std::string& profile = "paper") {
  RunOptions o;
  o.trial.condition = condition;
  o.trial.profile = profile;
  o.trial.iterations = n;
  o.trial.seed = 7;
  o.trial.measure_every = 250;
  o.checkpoint_every = 300;
  o.log_samples = true;
  o.out = out;
  return o;
}

// Every file of the run but provenance.json (timings, host), by name.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() == "provenance.json") continue;
    std::ifstream in(e.path(), std::ios::binary);
    m[e.path().filename().string()] = std::string((std::istreambuf_iterator<char>(in)), {});
  }
  return m;
}

// The caller's loop: produce, execute in an environment of its own, perceive.
void drive(RunSession& s, sim::Environment& env) {
  while (!s.complete()) {
    const Production& p = s.produce();
    const sim::Outcome o = env.execute(p.motor);
    s.perceive(p.motor, o.sensory, o.final);
  }
}

TEST(RunSession, ACallersLoopWritesTheFilesOfRunExperiment) {
  struct Case {
    const char* condition;
    const char* profile;
  };
  for (const Case c : {Case{"H1", "paper"}, Case{"H0-GB", "paper"}, Case{"F-RGB", "paper"},
                       Case{"H-RGB-P-AMB", "cogsci2016"}, Case{"M-NN-LP-AMB", "iros2016"}}) {
    const std::string name = std::string(c.condition) + "_" + c.profile;
    const fs::path a = fresh("loop_" + name), b = fresh("cpp_" + name);
    {
      RunSession s(options(a, c.condition, 900, c.profile));
      // The trial's environment, its scene stream where the trial left it
      // (a scene that draws: iros2016's distractors).
      sim::Environment env(s.trial().environment().shared_profile(), sim::EngineKind::analytic);
      env.set_random_state(s.trial().environment().random_state());
      drive(s, env);
      EXPECT_TRUE(s.complete());
    }
    run_experiment(options(b, c.condition, 900, c.profile));
    const auto fa = contents(a);
    EXPECT_EQ(fa, contents(b)) << name;
    EXPECT_TRUE(fa.count("samples.npy")) << name;
    EXPECT_FALSE(fs::exists(a / ".checkpoint")) << name;
  }
}

TEST(RunSession, ADroppedSessionLeavesAFolderThatResumesToTheSameFiles) {
  const fs::path a = fresh("dropped"), b = fresh("whole");
  {
    RunSession s(options(a, "H1", 1000));
    sim::Environment env(s.trial().environment().shared_profile(), sim::EngineKind::analytic);
    for (int i = 0; i < 750; ++i) {  // past two snapshots (every 300 main iterations)
      const Production& p = s.produce();
      const sim::Outcome o = env.execute(p.motor);
      s.perceive(p.motor, o.sensory, o.final);
    }
    EXPECT_FALSE(s.complete());
  }
  EXPECT_TRUE(fs::exists(a / ".checkpoint"));
  RunOptions again = options(a, "H1", 1000);
  again.resume = true;
  const RunResult r = run_experiment(again);
  EXPECT_EQ(r.resumed_from, 100 + 600);  // the last snapshot
  run_experiment(options(b, "H1", 1000));
  EXPECT_EQ(contents(a), contents(b));
}

TEST(RunSession, ACompleteRunIsRefusedMoreIterations) {
  const fs::path a = fresh("complete");
  run_experiment(options(a, "H0-GB", 200));
  RunOptions o = options(a, "H0-GB", 200);
  o.resume = true;
  RunSession s(o);
  EXPECT_TRUE(s.complete());
  EXPECT_TRUE(s.result().already_complete);
  try {
    s.produce();
    FAIL() << "produce() on a complete run";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is complete: its 300 iterations are done"),
              std::string::npos)
        << e.what();
  }
}

TEST(RunSession, ExecutingAnotherCommandIsLearntAsExecuted) {
  // The record is what was executed (the dataset log and samples.npy are
  // made of the records): the caller's command, not the one produced.
  const fs::path a = fresh("other_command");
  RunSession s(options(a, "H0-GB", 100));
  sim::Environment env(s.trial().environment().shared_profile(), sim::EngineKind::analytic);
  const std::vector<double> zero(env.motor_dims(), 0.0);
  s.produce();
  const sim::Outcome o = env.execute(zero);
  s.perceive(zero, o.sensory, o.final);
  EXPECT_EQ(s.trial().last().production.motor, zero);
}

}  // namespace
}  // namespace tooluse::learning
