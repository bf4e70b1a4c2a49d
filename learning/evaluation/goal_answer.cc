#include "learning/evaluation/goal_answer.h"

#include <algorithm>
#include <limits>

#include "core/named_values.h"
#include "learning/agents/flat_agent.h"
#include "learning/agents/hierarchical_agent.h"

namespace tooluse::learning {

namespace {

constexpr core::NamedValue<AnswerRule> kRules[] = {
    {"exploit", AnswerRule::exploit},
    {"dataset", AnswerRule::dataset},
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

AnswerRule parse_answer_rule(std::string_view name) {
  return core::parse_named(std::span<const core::NamedValue<AnswerRule>>(kRules), name,
                           "answer rule");
}

std::string_view to_string(AnswerRule rule) {
  return core::name_of(std::span<const core::NamedValue<AnswerRule>>(kRules), rule);
}

ModuleView module_view(const Agent& agent) {
  ModuleView v;
  if (const auto* h = dynamic_cast<const HierarchicalAgent*>(&agent)) {
    for (int k = 0; k < h->modules(); ++k) {
      v.modules.push_back(&h->module(k));
      v.producers.push_back(h->producers(k));
    }
  } else if (const auto* f = dynamic_cast<const FlatAgent*>(&agent)) {
    v.modules.push_back(&f->module());
    v.producers.emplace_back();
  }
  return v;
}

std::vector<int> modules_answering(const ModuleView& view, const SpaceDef& space) {
  std::vector<int> out;
  const std::vector<int> wanted = space.columns();
  for (std::size_t k = 0; k < view.modules.size(); ++k) {
    const SpaceDef& o = view.modules[k]->output();
    if (o.motor) continue;
    const std::vector<int> have = o.columns();
    const bool holds = std::all_of(wanted.begin(), wanted.end(), [&](int c) {
      return std::find(have.begin(), have.end(), c) != have.end();
    });
    if (holds) out.push_back(static_cast<int>(k));
  }
  return out;
}

ExploitAnswer::ExploitAnswer(const ModuleView& view, SpaceDef space, int motor_dims)
    : view_(view), space_(std::move(space)), motor_dims_(motor_dims) {
  const std::vector<int> wanted = space_.columns();
  for (int k : modules_answering(view_, space_)) {
    Candidate c;
    c.module = k;
    const std::vector<int> have = view_.modules[k]->output().columns();
    c.exact = have == wanted;
    if (!c.exact) {
      for (int w : wanted) {
        c.positions.push_back(
            static_cast<int>(std::find(have.begin(), have.end(), w) - have.begin()));
      }
      c.index = std::make_unique<NearestIndex>(space_.size, /*deduplicate=*/true);
    }
    candidates_.push_back(std::move(c));
  }
}

void ExploitAnswer::catch_up(Candidate& c) {
  // The module's outcomes on the goal's columns, added as the model grew
  // since the last checkpoint: its pair ids are the index's ids, and of
  // equal projections the oldest pair answers.
  const NearestNeighbourModel& model = view_.modules[c.module]->model;
  projected_.resize(c.positions.size());
  for (std::size_t i = c.index->size(); i < model.size(); ++i) {
    model.output_of_value(model.output_value(static_cast<std::uint32_t>(i)), point_);
    for (std::size_t j = 0; j < c.positions.size(); ++j) projected_[j] = point_[c.positions[j]];
    c.index->add(projected_);
  }
}

bool ExploitAnswer::nearest(Candidate& c, std::span<const double> goal, std::uint32_t& pair,
                            double& d2) {
  const NearestNeighbourModel& model = view_.modules[c.module]->model;
  if (model.size() == 0) return false;
  if (c.exact) {
    // The model's own inverse: its index and its tie rule among copies.
    pair = model.inverse_pair(goal, /*drawn=*/true);
    const double d = *model.nearest_output_distance(goal);
    d2 = d * d;
    return true;
  }
  catch_up(c);
  const Neighbour n = c.index->nearest(goal);
  pair = n.id;
  d2 = n.squared_distance;
  return true;
}

void ExploitAnswer::answer(std::span<const double> goal, GoalAnswer& out) {
  out.module = -1;
  out.tool = -1;
  std::uint32_t pair = NearestNeighbourModel::kNoPair;
  double best = kInfinity;
  int m = -1;
  for (Candidate& c : candidates_) {
    std::uint32_t p = 0;
    double d2 = 0;
    // Strictly nearer: of equally near modules the first in file order.
    if (nearest(c, goal, p, d2) && d2 < best) {
      best = d2;
      pair = p;
      m = c.module;
    }
  }
  out.module = m;
  if (candidates_.size() > 1) out.tool = m;
  while (m >= 0 && pair != NearestNeighbourModel::kNoPair) {
    const NearestNeighbourModel& model = view_.modules[m]->model;
    // The stored input, as it was learnt: no exploration noise.
    point_ = model.x(pair);
    if (model.input().motor) {
      out.motor = point_;
      return;
    }
    const std::vector<int>& from = view_.producers[m];
    int next = from.front();
    if (from.size() > 1) {
      // Exploit mode's tool: the producer that reached nearest this point.
      double nearest_d = kInfinity;
      int chosen = 0;
      for (std::size_t i = 0; i < from.size(); ++i) {
        const auto d = view_.modules[from[i]]->model.nearest_output_distance(point_);
        if (d && *d < nearest_d) {
          nearest_d = *d;
          chosen = static_cast<int>(i);
        }
      }
      next = from[chosen];
      out.tool = next;
    }
    m = next;
    pair = view_.modules[m]->model.inverse_pair(point_, /*drawn=*/false);
  }
  // No data on the way down: the rest command.
  out.motor.assign(static_cast<std::size_t>(motor_dims_), 0.0);
}

DatasetAnswer::DatasetAnswer(SpaceDef space, int motor_dims)
    : space_(std::move(space)), motor_dims_(motor_dims), index_(space_.size, true) {}

void DatasetAnswer::observe(std::span<const double> motor, std::span<const double> sensory) {
  const std::size_t before = index_.distinct();
  index_.add(space_.values(motor, sensory, scratch_));
  if (index_.distinct() > before) motors_.insert(motors_.end(), motor.begin(), motor.end());
}

void DatasetAnswer::answer(std::span<const double> goal, GoalAnswer& out) const {
  out.module = -1;
  out.tool = -1;
  if (index_.size() == 0) {
    out.motor.assign(static_cast<std::size_t>(motor_dims_), 0.0);
    return;
  }
  const Neighbour n = index_.nearest_distinct(goal, /*may_be_stored=*/false);
  const auto at = motors_.begin() + static_cast<std::ptrdiff_t>(n.id) * motor_dims_;
  out.motor.assign(at, at + motor_dims_);
  out.module = 0;  // the dataset itself
}

}  // namespace tooluse::learning
