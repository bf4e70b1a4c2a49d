#pragma once
// The flat architecture (docs/model.md §4.1): one module M (12) -> S (25, or the
// condition's goal space), with uniform motor commands (H0-MB), random goals
// (H0-GB) or SAGG-RIAC (H0-TR).
#include <memory>

#include "learning/agents/agent.h"
#include "learning/agents/condition.h"
#include "learning/agents/module.h"
#include "learning/interest/sagg_riac.h"
#include "sim/sensory.h"

namespace tooluse::learning {

class FlatAgent final : public Agent {
 public:
  // `space`: the module's output space (Condition::flat_space, resolved);
  // `ties`, `clip_noise`, `noise`, `noise_fraction`: its model's rules
  // (NearestNeighbourModel); `sagg_riac`: the tree's parameters for
  // FlatGoals::sagg_riac; `model`: the sensorimotor model (the module's
  // `model` key); `plugins`: a plug-in model for the module "flat"
  // (plugins.h; a flat agent reads no interest).
  FlatAgent(FlatGoals goals, SpaceDef space, int motor_dims, TieBreaker ties, bool clip_noise,
            bool noise = true, double noise_fraction = NearestNeighbourModel::kNoiseFraction,
            SaggRiacParams sagg_riac = {}, ModuleModel model = {},
            const Plugins& plugins = {});

  void produce(bool bootstrap, Random& random, Production& out) override;
  void perceive(const Production& p, std::span<const double> sensory, bool bootstrap,
                Random& random) override;
  void replay(const Production& p, std::span<const double> sensory, bool bootstrap) override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::vector<std::string> module_names() const override { return {}; }
  void interests(std::vector<double>& out) const override { out.clear(); }
  std::uint32_t learners() const override { return learners_; }

  const Module& module() const { return module_; }

 private:
  void learn(const Production& p, std::span<const double> sensory);

  FlatGoals goals_;
  SpaceDef motor_;
  Module module_;
  std::uint32_t learners_ = 0;
  std::vector<double> scratch_;  // a gathered output space's values
};

}  // namespace tooluse::learning
