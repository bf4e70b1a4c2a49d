#include "learning/agents/flat_agent.h"

#include "core/error.h"

#include "learning/interest/random_interest.h"
#include "learning/interest/sagg_riac.h"

namespace tooluse::learning {

namespace {

std::unique_ptr<InterestModel> flat_interest(FlatGoals goals, const SpaceDef& s,
                                             const SaggRiacParams& sagg_riac) {
  if (goals == FlatGoals::sagg_riac) return std::make_unique<SaggRiac>(s, sagg_riac);
  return std::make_unique<RandomInterest>(s);
}

}  // namespace

FlatAgent::FlatAgent(FlatGoals goals, SpaceDef space, int motor_dims, TieBreaker ties,
                     bool clip_noise, bool noise, double noise_fraction, SaggRiacParams sagg_riac,
                     ModuleModel model, const Plugins& plugins)
    : goals_(goals),
      motor_(motor_space(motor_dims)),
      module_("flat", motor_, space, flat_interest(goals, space, sagg_riac), ties,
              clip_noise, noise, nullptr, model) {
  module_.set_noise_fraction(noise_fraction);
  if (const auto it = plugins.models.find("flat"); it != plugins.models.end()) {
    module_.plugin = it->second;
  }
}

void FlatAgent::produce(bool bootstrap, Random& random, Production& out) {
  out.babbling = -1;
  out.goal.clear();
  out.choice = -1;
  out.choice_point.clear();
  if (bootstrap || goals_ == FlatGoals::none) {
    random.uniform_in(motor_.bounds, out.motor);
    return;
  }
  out.babbling = 0;
  module_.interest->sample_goal(random, out.goal);
  module_.inverse(out.goal, random, out.motor, /*drawn=*/true);
}

void FlatAgent::learn(const Production& p, std::span<const double> sensory) {
  // H0-MB never reads its model: it keeps none, which saves the memory and
  // the index upkeep of 300 000 points.
  learners_ = 0;
  if (goals_ == FlatGoals::none) return;
  const std::span<const double> y = module_.output().values(p.motor, sensory, scratch_);
  if (module_.plugin) {
    module_.model.update(p.motor, y);
    module_.plugin->update(p.motor, y);
  } else if (module_.lwlr) {
    module_.lwlr->update(p.motor, y);
  } else {
    module_.model.update(p.motor, y);
  }
  learners_ = 1;
}

void FlatAgent::perceive(const Production& p, std::span<const double> sensory, bool bootstrap,
                         Random& random) {
  learn(p, sensory);
  if (!bootstrap && p.babbling == 0) {
    module_.interest->update(p.goal, module_.output().values(p.motor, sensory, scratch_), random);
  }
}

void FlatAgent::replay(const Production& p, std::span<const double> sensory, bool bootstrap) {
  // A log record is outside input: it must fit this module before it is used.
  const SpaceDef& out = module_.output();
  const std::vector<int> columns = out.columns();
  const bool fits = p.motor.size() == motor_.bounds.size() && p.babbling >= -1 &&
                    p.babbling <= 0 && sensory.size() > static_cast<std::size_t>(columns.back()) &&
                    (p.babbling < 0 || p.goal.size() == static_cast<std::size_t>(out.size));
  if (!fits) throw core::InputError("checkpoint: a dataset log record does not fit this condition");
  learn(p, sensory);
  if (!bootstrap && p.babbling == 0) {
    module_.interest->replay(p.goal, module_.output().values(p.motor, sensory, scratch_));
  }
}

void FlatAgent::save(std::ostream& out) const { module_.interest->save(out); }
void FlatAgent::load(std::istream& in) { module_.interest->load(in); }

}  // namespace tooluse::learning
