#pragma once
// The six-module hierarchy (SPEC §4.1, §4.4-§4.6, Fig. 2 of the draft):
//   mod1 M -> S_Hand, mod2 S_Hand -> S_Stick1, mod3 S_Stick1 -> S_Object,
//   mod4 S_Object -> S_Boxes, mod5 S_Hand -> S_Stick2, mod6 S_Stick2 -> S_Object.
// The babbling module's goal is inverted down the chain to a motor command;
// mod4's input comes from mod3 or mod6, the tool choice.
#include <array>
#include <vector>

#include "learning/agent.h"
#include "learning/condition.h"
#include "learning/learning_params.h"
#include "learning/module.h"
#include "sim/sensory.h"

namespace tooluse::learning {

class HierarchicalAgent final : public Agent {
 public:
  static constexpr int kModules = 6;
  static constexpr int kStick1Tool = 2;  // mod3
  static constexpr int kStick2Tool = 5;  // mod6
  static constexpr int kObjectModule = 3;  // mod4, whose input needs a tool

  // `rest_sensory`: the sensory vector of the zero motor command (the rest
  // values of SPEC §4.6). `seed`: the trial's, from which each module's
  // tie rule derives its own (no draw from the trial's random stream).
  HierarchicalAgent(const Condition& condition, const LearningParams& params, int motor_dims,
                    const sim::SensoryLayout& layout, std::vector<double> rest_sensory,
                    std::uint64_t seed);

  void produce(bool bootstrap, Random& random, Production& out) override;
  void perceive(const Production& p, std::span<const double> sensory, bool bootstrap,
                Random& random) override;
  void replay(const Production& p, std::span<const double> sensory, bool bootstrap) override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::vector<std::string> module_names() const override;
  void interests(std::vector<double>& out) const override;
  std::uint32_t learners() const override { return learners_; }

  const Module& module(int k) const { return modules_[k]; }
  // Which modules learn from a trial (bit k = module k), by the rule.
  std::uint32_t learner_mask(const Production& p, std::span<const double> sensory,
                             bool bootstrap) const;
  // The module whose output is module k's input (-1 for mod1; -2 for mod4:
  // the tool choice decides).
  static int producer(int k);

 private:
  void learn(const Production& p, std::span<const double> sensory, bool bootstrap);

  Condition condition_;
  LearningParams params_;
  SpaceDef motor_;
  std::vector<Module> modules_;
  std::vector<double> rest_;
  std::uint32_t learners_ = 0;
  std::vector<double> interests_scratch_;
  std::vector<double> point_, next_;
};

}  // namespace tooluse::learning
