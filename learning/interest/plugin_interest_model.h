#pragma once
// A plug-in interest (learning/agents/plugins.h) as a module's interest
// model: goals drawn uniformly in the output space, as the study's modules
// draw theirs; update and interest asked of the plug-in. It keeps no state
// of its own: a resume replays the log into the plug-in's update(), so a
// plug-in that learns only from its updates is rebuilt exactly.
#include <memory>

#include "learning/agents/plugins.h"
#include "learning/interest/interest_model.h"
#include "learning/models/space.h"

namespace tooluse::learning {

class PluginInterestModel final : public InterestModel {
 public:
  PluginInterestModel(SpaceDef space, std::shared_ptr<PluginInterest> plugin)
      : space_(std::move(space)), plugin_(std::move(plugin)) {}

  void sample_goal(Random& random, std::vector<double>& goal) override {
    random.uniform_in(space_.bounds, goal);
  }
  void update(std::span<const double> goal, std::span<const double> reached,
              Random& /*random*/) override {
    plugin_->update(goal, reached);
  }
  double interest() const override { return plugin_->interest(); }
  void replay(std::span<const double> goal, std::span<const double> reached) override {
    plugin_->update(goal, reached);
  }
  void save(std::ostream& /*out*/) const override {}
  void load(std::istream& /*in*/) override {}

 private:
  SpaceDef space_;
  std::shared_ptr<PluginInterest> plugin_;
};

}  // namespace tooluse::learning
