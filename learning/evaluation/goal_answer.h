#pragma once
// How a learner answers a test goal (docs/competence.md): the motor command
// it would execute to reach a point it did not choose, from what it has
// learnt, without exploration noise and without learning from the answer.
// Two rules:
//   exploit: the learner's own models. The goal's space must be (part of)
//     some module's output; of the modules whose output holds its columns,
//     the one whose nearest stored outcome (on those columns) is nearest
//     the goal inverts it, and each point below is inverted by the module
//     producing it; where several produce it (the study's tool), again the
//     one with the nearest stored outcome. A module learning with LWLR
//     optimises its input from that pair's, as its inverse does, without
//     the noise. No draw: an empty model answers with the zero motor
//     command (the arm at rest).
//   dataset: every iteration the trial made, as one nearest-neighbour model
//     from the motor space to the goal's space: the authors' measure of
//     their next study, which replayed a trial's log into such a model. It
//     asks what the learner's experience holds, whatever its architecture.
// Both read the agent's models and change nothing in them.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "learning/agents/agent.h"
#include "learning/agents/module.h"
#include "learning/models/nearest_index.h"
#include "learning/models/space.h"

namespace tooluse::learning {

enum class AnswerRule { exploit, dataset };
AnswerRule parse_answer_rule(std::string_view name);  // InputError names the known
std::string_view to_string(AnswerRule rule);

struct GoalAnswer {
  std::vector<double> motor;
  int module = -1;  // the module that inverted the goal; -1: none (no data, the rest command)
  // Where several modules could answer (a goal in the study's object space:
  // mod3 with stick 1, mod6 with stick 2) or produce a point on the way
  // down, the module chosen: its input is the tool. -1: no choice.
  int tool = -1;
};

// An agent's modules and who produces each one's input, for either kind.
struct ModuleView {
  std::vector<const Module*> modules;
  std::vector<std::vector<int>> producers;  // per module, in file order; empty: motor
};
ModuleView module_view(const Agent& agent);

// The modules whose output holds every column of `space`, in file order.
std::vector<int> modules_answering(const ModuleView& view, const SpaceDef& space);

class ExploitAnswer {
 public:
  // `view` must outlive this. Requires modules_answering(view, space) to be
  // non-empty (the caller says which goal set cannot be asked, and why).
  ExploitAnswer(const ModuleView& view, SpaceDef space, int motor_dims);
  void answer(std::span<const double> goal, GoalAnswer& out);

 private:
  struct Candidate {
    int module = 0;
    bool exact = false;          // the module's output is the space itself
    std::vector<int> positions;  // else: where the space's columns are in its output
    std::unique_ptr<NearestIndex> index;  // else: its outcomes on those columns, kept up to date
  };
  void catch_up(Candidate& c);
  // The nearest stored outcome's pair and squared distance; false when empty.
  bool nearest(Candidate& c, std::span<const double> goal, std::uint32_t& pair, double& d2);
  // An LWLR module's answer to `goal` (on its output's `positions`; all
  // when empty) into point_, from the stored pair `start`.
  void invert_lwlr(const LwlrModel& model, std::span<const double> goal,
                   std::span<const int> positions, std::uint32_t start);

  const ModuleView& view_;
  SpaceDef space_;
  int motor_dims_;
  std::vector<Candidate> candidates_;
  std::vector<double> point_, projected_, asked_;
};

class DatasetAnswer {
 public:
  DatasetAnswer(SpaceDef space, int motor_dims);
  // Every iteration, bootstrap included, in order.
  void observe(std::span<const double> motor, std::span<const double> sensory);
  void answer(std::span<const double> goal, GoalAnswer& out) const;

 private:
  SpaceDef space_;
  int motor_dims_;
  NearestIndex index_;          // the space's values, each distinct one once (the oldest)
  std::vector<double> motors_;  // per distinct value, the motor of its first iteration
  std::vector<double> scratch_;
};

}  // namespace tooluse::learning
