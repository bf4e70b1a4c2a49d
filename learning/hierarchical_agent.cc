#include "learning/hierarchical_agent.h"

#include <istream>
#include <ostream>

#include "learning/module_choice.h"
#include "learning/progress_interest.h"
#include "learning/tool_choice.h"

namespace tooluse::learning {

namespace {

struct ModuleDef {
  const char* name;
  const char* input;  // "motor" or a sensory space
  const char* output;
};
constexpr std::array<ModuleDef, HierarchicalAgent::kModules> kDefs = {{
    {"mod1", "motor", "hand"},
    {"mod2", "hand", "stick1"},
    {"mod3", "stick1", "object"},
    {"mod4", "object", "boxes"},
    {"mod5", "hand", "stick2"},
    {"mod6", "stick2", "object"},
}};

}  // namespace

int HierarchicalAgent::producer(int k) {
  static constexpr std::array<int, kModules> p = {-1, 0, 1, -2, 0, 4};
  return p[k];
}

HierarchicalAgent::HierarchicalAgent(const Condition& condition, const LearningParams& params,
                                     int motor_dims, const sim::SensoryLayout& layout,
                                     std::vector<double> rest_sensory, std::uint64_t seed)
    : condition_(condition),
      params_(params),
      motor_(motor_space(motor_dims)),
      rest_(std::move(rest_sensory)) {
  modules_.reserve(kModules);
  for (std::size_t k = 0; k < kDefs.size(); ++k) {
    const ModuleDef& d = kDefs[k];
    SpaceDef in = std::string(d.input) == "motor" ? motor_ : sensory_space(layout, d.input);
    SpaceDef out = sensory_space(layout, d.output);
    auto interest = std::make_unique<ProgressInterest>(out, params_.interest, params_.window(),
                                                       params_.competence_floor);
    modules_.emplace_back(d.name, std::move(in), std::move(out), std::move(interest),
                          TieBreaker(params_.neighbour_ties, mix_seed(seed, k)),
                          params_.motor_clip == MotorClip::inverse);
  }
}

std::vector<std::string> HierarchicalAgent::module_names() const {
  std::vector<std::string> names;
  for (const Module& m : modules_) names.push_back(m.name);
  return names;
}

void HierarchicalAgent::interests(std::vector<double>& out) const {
  out.clear();
  for (const Module& m : modules_) out.push_back(m.interest->interest());
}

void HierarchicalAgent::produce(bool bootstrap, Random& random, Production& out) {
  out.babbling = -1;
  out.goal.clear();
  out.tool = -1;
  out.tool_point.clear();
  if (bootstrap) {
    random.uniform_in(motor_.bounds, out.motor);
    return;
  }
  // SPEC §4.7: read the interests, choose the babbling module, sample its
  // goal, invert down the chain choosing the tool where needed.
  interests(interests_scratch_);
  const int k =
      choose_module(condition_.module_choice, interests_scratch_, params_.choice_ties, random);
  out.babbling = k;
  modules_[k].interest->sample_goal(random, out.goal);
  point_ = out.goal;
  int m = k;
  while (true) {
    modules_[m].model.inverse(point_, random, next_);
    if (m == 0) break;  // mod1's inverse is the motor command, noise added and clipped
    int below = producer(m);
    if (below == -2) {
      out.tool = choose_tool(condition_.tool_choice, params_.choice_ties, modules_[kStick1Tool],
                             modules_[kStick2Tool], next_, random);
      out.tool_point = next_;
      below = out.tool == 0 ? kStick1Tool : kStick2Tool;
    }
    point_.swap(next_);
    m = below;
  }
  out.motor = next_;
}

std::uint32_t HierarchicalAgent::learner_mask(const Production& p,
                                              std::span<const double> sensory,
                                              bool bootstrap) const {
  std::uint32_t mask = 0;
  if (params_.rule == LearningRule::informative) {
    for (int k = 0; k < kModules; ++k) {
      const SpaceDef& in = modules_[k].input();
      if (in.motor || left_rest(in.slice(p.motor, sensory), in.slice(p.motor, rest_))) {
        mask |= 1u << k;
      }
    }
    return mask;
  }
  if (params_.rule == LearningRule::all || bootstrap || p.babbling < 0) {
    return (1u << kModules) - 1;
  }
  // The production chain...
  for (int m = p.babbling; m >= 0;) {
    mask |= 1u << m;
    int below = producer(m);
    if (below == -2) below = p.tool == 0 ? kStick1Tool : kStick2Tool;
    m = below;
  }
  // ...plus every module that (transitively) uses the babbling module's output.
  std::uint32_t users = 1u << p.babbling;
  bool grew = true;
  while (grew) {
    grew = false;
    for (int u = 0; u < kModules; ++u) {
      if (users & (1u << u)) continue;
      for (int v = 0; v < kModules; ++v) {
        if ((users & (1u << v)) && modules_[u].input().name == modules_[v].output().name) {
          users |= 1u << u;
          grew = true;
          break;
        }
      }
    }
  }
  return mask | users;
}

void HierarchicalAgent::learn(const Production& p, std::span<const double> sensory,
                              bool bootstrap) {
  learners_ = learner_mask(p, sensory, bootstrap);
  // Bottom-up; nearest-neighbour models draw nothing, so the order only
  // documents the data flow.
  static constexpr std::array<int, kModules> order = {0, 1, 4, 2, 5, 3};
  for (int k : order) {
    if (!(learners_ & (1u << k))) continue;
    Module& mod = modules_[k];
    mod.model.update(mod.input().slice(p.motor, sensory), mod.output().slice(p.motor, sensory));
  }
}

void HierarchicalAgent::perceive(const Production& p, std::span<const double> sensory,
                                 bool bootstrap, Random& random) {
  learn(p, sensory, bootstrap);
  if (bootstrap || p.babbling < 0) return;
  Module& b = modules_[p.babbling];
  b.interest->update(p.goal, b.output().slice(p.motor, sensory), random);
}

void HierarchicalAgent::replay(const Production& p, std::span<const double> sensory,
                               bool bootstrap) {
  learn(p, sensory, bootstrap);
  if (bootstrap || p.babbling < 0) return;
  Module& b = modules_[p.babbling];
  b.interest->replay(p.goal, b.output().slice(p.motor, sensory));
}

void HierarchicalAgent::save(std::ostream& out) const {
  for (const Module& m : modules_) m.interest->save(out);
}

void HierarchicalAgent::load(std::istream& in) {
  for (Module& m : modules_) m.interest->load(in);
}

}  // namespace tooluse::learning
