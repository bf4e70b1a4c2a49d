#pragma once
// A hierarchy of modules from a module graph (module_graph.h; the study's is
// assets/architectures/hierarchy.toml: docs/model.md §4.1, §4.4-§4.6, Fig. 2 of the
// draft). Each iteration one module babbles, chosen by the interests; its
// goal is inverted down the graph to a motor command: a module's input is
// the output of the module below it, and where several modules produce that
// space the condition's choice rule picks one (in the study, the tool).
#include <array>
#include <cstdint>
#include <vector>

#include "learning/agents/agent.h"
#include "learning/agents/condition.h"
#include "learning/agents/learning_params.h"
#include "learning/agents/module.h"
#include "sim/sensory.h"

namespace tooluse::learning {

class HierarchicalAgent final : public Agent {
 public:
  // `rest_sensory`: the sensory vector of the zero motor command (the rest
  // values of docs/model.md §4.6). `seed`: the trial's, from which each module's
  // tie rule derives its own (no draw from the trial's random stream).
  HierarchicalAgent(const Condition& condition, const LearningParams& params, int motor_dims,
                    const sim::SensoryLayout& layout, std::vector<double> rest_sensory,
                    std::uint64_t seed, const Plugins& plugins = {});

  void produce(bool bootstrap, Random& random, Production& out) override;
  void perceive(const Production& p, std::span<const double> sensory, bool bootstrap,
                Random& random) override;
  void replay(const Production& p, std::span<const double> sensory, bool bootstrap) override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::vector<std::string> module_names() const override;
  void interests(std::vector<double>& out) const override;
  std::uint32_t learners() const override { return learners_; }

  int modules() const { return static_cast<int>(modules_.size()); }
  const Module& module(int k) const { return modules_[k]; }
  // The modules producing module k's input, in file order (empty: motor).
  const std::vector<int>& producers(int k) const { return condition_.graph->producers[k]; }
  // Which modules learn from a trial (bit k = module k), by the rule.
  std::uint32_t learner_mask(const Production& p, std::span<const double> sensory,
                             bool bootstrap) const;

 private:
  void learn(const Production& p, std::span<const double> sensory, bool bootstrap);
  // The module below m in production p (p.choice picks among several).
  int below(int m, const Production& p) const;

  Condition condition_;
  LearningParams params_;
  SpaceDef motor_;
  std::vector<Module> modules_;
  std::vector<std::vector<const Module*>> candidates_;  // per module: its input's producers
  // Pointers into modules_: not copyable or movable.
  HierarchicalAgent(const HierarchicalAgent&) = delete;
  HierarchicalAgent& operator=(const HierarchicalAgent&) = delete;
  std::vector<double> rest_;
  std::uint32_t learners_ = 0;
  std::vector<double> interests_scratch_;
  std::vector<double> point_, next_;
  std::array<std::uint32_t, kMaxModules> pairs_{};  // learn(): each learner's new pair
  std::vector<int> learn_order_;  // every module, each after its producers
  mutable std::vector<double> scratch_a_, scratch_b_;  // gathered spaces' values
};

}  // namespace tooluse::learning
