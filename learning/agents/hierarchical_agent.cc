#include "learning/agents/hierarchical_agent.h"

#include <cassert>
#include <istream>
#include <map>
#include <memory>
#include <ostream>

#include "core/error.h"
#include "learning/agents/module_choice.h"
#include "learning/agents/producer_choice.h"
#include "learning/interest/plugin_interest_model.h"
#include "learning/interest/progress_interest.h"

namespace tooluse::learning {

HierarchicalAgent::HierarchicalAgent(const Condition& condition, const LearningParams& params,
                                     int motor_dims, const sim::SensoryLayout& layout,
                                     std::vector<double> rest_sensory, std::uint64_t seed,
                                     const Plugins& plugins)
    : condition_(condition),
      params_(params),
      motor_(motor_space(motor_dims)),
      rest_(std::move(rest_sensory)) {
  const ModuleGraph& g = *condition_.graph;
  assert(!g.modules.empty() && g.modules.size() <= kMaxModules);  // load_module_graph checks
  check_against(g, layout, motor_dims);
  modules_.reserve(g.modules.size());
  // One store of input values per space that several modules read (H1's
  // hand: mod2 and mod5), learning/models/input_rows.h.
  // Nearest-neighbour models only: an LWLR model keeps its own inputs.
  std::map<std::string, int> readers;
  for (const ModuleSpec& d : g.modules) readers[d.input] += d.model.kind == ModelKind::nn;
  std::map<std::string, std::shared_ptr<InputRows>> shared;
  for (std::size_t k = 0; k < g.modules.size(); ++k) {
    const ModuleSpec& d = g.modules[k];
    SpaceDef in = resolve_space(g, layout, motor_dims, d.input, d.line);
    SpaceDef out = resolve_space(g, layout, motor_dims, d.output, d.line);
    std::shared_ptr<InputRows> inputs;
    if (readers[d.input] > 1 && d.model.kind == ModelKind::nn) {
      auto& store = shared[d.input];
      if (!store) store = std::make_shared<InputRows>(in.size, /*shared=*/true);
      inputs = store;
    }
    std::unique_ptr<InterestModel> interest;
    if (const auto it = plugins.interests.find(d.name); it != plugins.interests.end()) {
      interest = std::make_unique<PluginInterestModel>(out, it->second);
    } else {
      interest = std::make_unique<ProgressInterest>(
          out, params_.interest, params_.window(), params_.competence_floor,
          params_.deviation_neighbours, params_.local_interest_neighbours);
    }
    modules_.emplace_back(d.name, std::move(in), std::move(out), std::move(interest),
                          TieBreaker(params_.neighbour_ties, mix_seed(seed, k)),
                          params_.motor_clip == MotorClip::inverse, d.noise, std::move(inputs),
                          d.model);
    modules_.back().set_noise_fraction(params_.exploration_noise);
    if (const auto it = plugins.models.find(d.name); it != plugins.models.end()) {
      modules_.back().plugin = it->second;
    }
  }
  // The modules a choice picks among, per module whose input several produce
  // (modules_ is complete: the pointers stay valid). A module whose input
  // one module produces reads its inputs from that one's outputs, when
  // both are nearest-neighbour models.
  candidates_.resize(modules_.size());
  for (std::size_t k = 0; k < modules_.size(); ++k) {
    for (int j : g.producers[k]) candidates_[k].push_back(&modules_[j]);
    if (g.producers[k].size() == 1 && modules_[k].nearest_neighbour() &&
        modules_[g.producers[k][0]].nearest_neighbour()) {
      modules_[k].model.read_inputs_from(modules_[g.producers[k][0]].model);
    }
  }
  // learn() updates producers before the modules that read them: depth
  // first over the producers, in file order otherwise (the graph has no
  // cycle: load_module_graph).
  std::vector<bool> placed(modules_.size(), false);
  auto place = [&](auto&& self, int k) -> void {
    if (placed[k]) return;
    placed[k] = true;
    for (int j : g.producers[k]) self(self, j);
    learn_order_.push_back(k);
  };
  for (int k = 0; k < modules(); ++k) place(place, k);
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

int HierarchicalAgent::below(int m, const Production& p) const {
  const std::vector<int>& from = producers(m);
  if (from.empty()) return -1;
  return from.size() == 1 ? from[0] : from[p.choice];
}

void HierarchicalAgent::produce(bool bootstrap, Random& random, Production& out) {
  out.babbling = -1;
  out.goal.clear();
  out.choice = -1;
  out.choice_point.clear();
  if (bootstrap) {
    random.uniform_in(motor_.bounds, out.motor);
    return;
  }
  // docs/model.md §4.7: read the interests, choose the babbling module, sample its
  // goal, invert down the graph choosing among producers where needed.
  interests(interests_scratch_);
  const int k = choose_module(condition_.module_choice, interests_scratch_, params_.choice_ties,
                              random, condition_.module_epsilon);
  out.babbling = k;
  modules_[k].interest->sample_goal(random, out.goal);
  point_ = out.goal;
  int m = k;
  // Below the babbling module, each point asked for is an input the module
  // above stored, without noise; when the module below learnt from the
  // same trial, its index of that value is the link (learn()), and its
  // inverse needs no lookup: the same answer and draws as inverse(point_).
  // Nor does the module above then need to put that input together (a few
  // cache misses in the producer's index): it is the value the link names,
  // bit for bit (NearestNeighbourModel::update()), and only where the link
  // does not serve is it read (no draw is skipped: a module without noise
  // draws nothing for its input). An LWLR module has no links (it reads no
  // producer's values: the constructor), so point_ holds what it is asked.
  std::uint32_t link = NearestNeighbourModel::kNoLink;
  bool asked = true;  // point_ holds the value asked for (else only `link` names it)
  while (true) {
    const std::vector<int>& from = producers(m);
    // A plug-in is asked once it holds a pair; before, the module draws a
    // random input as the built-in model does (the nearest-neighbour path
    // below: an empty model, no link).
    if (PluginModel* plugin = modules_[m].plugin.get(); plugin && modules_[m].model.size() > 0) {
      assert(asked);
      next_.resize(static_cast<std::size_t>(modules_[m].input().size));
      plugin->infer(point_, next_);
    } else if (const LwlrModel* lwlr = modules_[m].lwlr.get()) {
      assert(asked);
      lwlr->inverse(point_, random, next_);
    } else {
      const NearestNeighbourModel& model = modules_[m].model;
      std::uint32_t pair = NearestNeighbourModel::kNoPair;
      if (link == NearestNeighbourModel::kNoLink || !model.inverse_pair_of_value(link, pair)) {
        if (!asked) model.output_of_value(link, point_);
        pair = model.inverse_pair(point_, /*drawn=*/m == k);  // k's goal is drawn
      }
      link = from.size() == 1 && pair != NearestNeighbourModel::kNoPair && !model.explores()
                 ? model.input_link(pair)
                 : NearestNeighbourModel::kNoLink;
      if (link != NearestNeighbourModel::kNoLink) {
        asked = false;
        m = from[0];
        continue;
      }
      model.take_input(pair, random, next_);
    }
    if (from.empty()) break;  // m's input is the motor space: next_ is the command
    if (from.size() > 1) {
      out.choice = choose_producer(condition_.choice, condition_.choice_epsilon,
                                   params_.choice_ties, candidates_[m], next_, random);
      out.choice_point = next_;
    }
    asked = true;
    m = below(m, out);
    point_.swap(next_);
  }
  out.motor = next_;
}

std::uint32_t HierarchicalAgent::learner_mask(const Production& p,
                                              std::span<const double> sensory,
                                              bool bootstrap) const {
  const int n = modules();
  const std::uint32_t everyone = n == 32 ? ~0u : (1u << n) - 1;
  std::uint32_t mask = 0;
  if (params_.rule == LearningRule::informative) {
    for (int k = 0; k < n; ++k) {
      const SpaceDef& in = modules_[k].input();
      if (in.motor || left_rest(in.values(p.motor, sensory, scratch_a_),
                                in.values(p.motor, rest_, scratch_b_))) {
        mask |= 1u << k;
      }
    }
    return mask;
  }
  if (params_.rule == LearningRule::all || bootstrap || p.babbling < 0) return everyone;
  // The production chain...
  for (int m = p.babbling; m >= 0; m = below(m, p)) mask |= 1u << m;
  // ...plus every module that (transitively) uses the babbling module's output.
  std::uint32_t users = 1u << p.babbling;
  bool grew = true;
  while (grew) {
    grew = false;
    for (int u = 0; u < n; ++u) {
      if (users & (1u << u)) continue;
      for (int v = 0; v < n; ++v) {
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
  // The models draw nothing when they learn, so the order of the updates
  // does not matter to what they learn: producers first (learn_order_), so
  // that a learner whose input one module produces, and which that module
  // also learnt from this trial as its output, can name that module's pair.
  // Its input is then read from there, and the link is produce()'s
  // shortcut (nearest-neighbour models both: the constructor).
  for (const int k : learn_order_) {
    if (!(learners_ & (1u << k))) continue;
    Module& mod = modules_[k];
    if (mod.plugin) {
      // Its store keeps the pairs (for what the agents read of it); no
      // links into or out of it.
      const std::span<const double> x = mod.input().values(p.motor, sensory, scratch_a_);
      const std::span<const double> y = mod.output().values(p.motor, sensory, scratch_b_);
      pairs_[k] = mod.model.update(x, y, NearestNeighbourModel::kNoPair);
      mod.plugin->update(x, y);
      continue;
    }
    if (mod.lwlr) {
      pairs_[k] = mod.lwlr->update(mod.input().values(p.motor, sensory, scratch_a_),
                                   mod.output().values(p.motor, sensory, scratch_b_));
      continue;
    }
    const std::vector<int>& from = producers(k);
    const std::uint32_t producer_pair =
        from.size() == 1 && (learners_ & (1u << from[0])) && modules_[from[0]].nearest_neighbour()
            ? pairs_[from[0]]
            : NearestNeighbourModel::kNoPair;
    pairs_[k] = mod.model.update(mod.input().values(p.motor, sensory, scratch_a_),
                                 mod.output().values(p.motor, sensory, scratch_b_), producer_pair);
  }
}

void HierarchicalAgent::perceive(const Production& p, std::span<const double> sensory,
                                 bool bootstrap, Random& random) {
  learn(p, sensory, bootstrap);
  if (bootstrap || p.babbling < 0) return;
  Module& b = modules_[p.babbling];
  b.interest->update(p.goal, b.output().values(p.motor, sensory, scratch_a_), random);
}

void HierarchicalAgent::replay(const Production& p, std::span<const double> sensory,
                               bool bootstrap) {
  // A log record is outside input: it must fit this graph before it is used.
  const int n = modules();
  bool fits = p.babbling >= -1 && p.babbling < n && p.motor.size() == motor_.bounds.size() &&
              sensory.size() == rest_.size();
  for (int m = p.babbling; fits && m >= 0;) {
    const std::vector<int>& from = producers(m);
    if (from.empty()) break;
    fits = from.size() == 1 || (p.choice >= 0 && p.choice < static_cast<int>(from.size()));
    if (fits) m = below(m, p);
  }
  if (fits && p.babbling >= 0) {
    fits = p.goal.size() == static_cast<std::size_t>(modules_[p.babbling].output().size);
  }
  if (!fits) {
    throw core::InputError("checkpoint: a dataset log record does not fit this architecture");
  }
  learn(p, sensory, bootstrap);
  if (bootstrap || p.babbling < 0) return;
  Module& b = modules_[p.babbling];
  b.interest->replay(p.goal, b.output().values(p.motor, sensory, scratch_a_));
}

void HierarchicalAgent::save(std::ostream& out) const {
  for (const Module& m : modules_) m.interest->save(out);
}

void HierarchicalAgent::load(std::istream& in) {
  for (Module& m : modules_) m.interest->load(in);
}

}  // namespace tooluse::learning
