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
  const Module& module = *view_.modules[c.module];
  projected_.resize(c.positions.size());
  for (std::size_t i = c.index->size(); i < module.size(); ++i) {
    if (module.lwlr) {
      point_ = module.lwlr->y(i);
    } else {
      module.model.output_of_value(module.model.output_value(static_cast<std::uint32_t>(i)), point_);
    }
    for (std::size_t j = 0; j < c.positions.size(); ++j) projected_[j] = point_[c.positions[j]];
    c.index->add(projected_);
  }
}

bool ExploitAnswer::nearest(Candidate& c, std::span<const double> goal, std::uint32_t& pair,
                            double& d2) {
  const Module& module = *view_.modules[c.module];
  if (module.size() == 0) return false;
  if (c.exact) {
    // The model's own inverse: its index and its tie rule among copies.
    pair = module.lwlr ? module.lwlr->nearest_output_pair(goal)
                       : module.model.inverse_pair(goal, /*drawn=*/true);
    const double d = *module.nearest_output_distance(goal);
    d2 = d * d;
    return true;
  }
  catch_up(c);
  const Neighbour n = c.index->nearest(goal);
  pair = n.id;
  d2 = n.squared_distance;
  return true;
}

void ExploitAnswer::invert_lwlr(const LwlrModel& model, std::span<const double> goal,
                                std::span<const int> positions, std::uint32_t start) {
  // From the stored input of the pair nearest the goal, the model's own
  // optimisation, without its exploration noise; a model that does not
  // answer yet (fewer than k pairs, or every outcome the same) would draw
  // at random, so it answers with that stored input instead.
  point_ = model.x(start);
  if (model.answers()) model.optimise_from(goal, positions, point_);
}

void ExploitAnswer::answer(std::span<const double> goal, GoalAnswer& out) {
  out.module = -1;
  out.tool = -1;
  std::uint32_t pair = NearestNeighbourModel::kNoPair;
  double best = kInfinity;
  int m = -1;
  const Candidate* chosen = nullptr;
  for (Candidate& c : candidates_) {
    std::uint32_t p = 0;
    double d2 = 0;
    // Strictly nearer: of equally near modules the first in file order.
    if (nearest(c, goal, p, d2) && d2 < best) {
      best = d2;
      pair = p;
      m = c.module;
      chosen = &c;
    }
  }
  out.module = m;
  if (candidates_.size() > 1) out.tool = m;
  bool first = true;
  while (m >= 0 && pair != NearestNeighbourModel::kNoPair) {
    const Module& module = *view_.modules[m];
    if (module.lwlr) {
      // The goal on the columns it names at first, then the whole point
      // a module above asked for.
      if (first) {
        invert_lwlr(*module.lwlr, goal, chosen->exact ? std::span<const int>() : chosen->positions,
                    pair);
      } else {
        asked_ = point_;
        invert_lwlr(*module.lwlr, asked_, {}, pair);
      }
    } else {
      // The stored input, as it was learnt: no exploration noise.
      point_ = module.model.x(pair);
    }
    first = false;
    if (module.input().motor) {
      out.motor = point_;
      return;
    }
    const std::vector<int>& from = view_.producers[m];
    int next = from.front();
    if (from.size() > 1) {
      // Exploit mode's tool: the producer that reached nearest this point.
      double nearest_d = kInfinity;
      int chosen_producer = 0;
      for (std::size_t i = 0; i < from.size(); ++i) {
        const auto d = view_.modules[from[i]]->nearest_output_distance(point_);
        if (d && *d < nearest_d) {
          nearest_d = *d;
          chosen_producer = static_cast<int>(i);
        }
      }
      next = from[chosen_producer];
      out.tool = next;
    }
    m = next;
    const Module& below = *view_.modules[m];
    if (below.size() == 0) break;
    pair = below.lwlr ? below.lwlr->nearest_output_pair(point_)
                      : below.model.inverse_pair(point_, /*drawn=*/false);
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
