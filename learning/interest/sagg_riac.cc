#include "learning/interest/sagg_riac.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>

#include <cereal/archives/binary.hpp>
#include <cereal/types/vector.hpp>

#include "core/error.h"
#include "learning/interest/competence.h"

namespace tooluse::learning {

SaggRiac::SaggRiac(SpaceDef space, SaggRiacParams params)
    : space_(std::move(space)), params_(params) {
  Node root;
  for (const auto& b : space_.bounds) {
    root.lo.push_back(b.min);
    root.hi.push_back(b.max);
  }
  nodes_.push_back(std::move(root));
  index_leaves();
}

void SaggRiac::index_leaves() {
  leaves_.clear();
  leaf_volume_.clear();
  leaf_value_.clear();
  position_.assign(nodes_.size(), -1);
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
    if (nodes_[i].split_dim >= 0) continue;
    position_[i] = static_cast<int>(leaves_.size());
    leaves_.push_back(i);
    leaf_volume_.push_back(volume(nodes_[i]));
    leaf_value_.push_back(nodes_[i].progress * leaf_volume_.back());
  }
  leaf_weight_.assign(leaves_.size(), 0);
  weight_divisor_ = 0;  // every weight is computed at the next draw
  prefix_from_ = 0;
  stale_.clear();
}

void SaggRiac::leaf_changed(int node) {
  const int p = position_[node];
  leaf_value_[p] = nodes_[node].progress * leaf_volume_[p];
  stale_.push_back(node);
}

double SaggRiac::progress(const std::vector<std::uint32_t>& ids) const {
  const std::size_t n = std::min<std::size_t>(ids.size(), params_.progress_goals);
  std::vector<double>& c = progress_scratch_;
  c.clear();
  for (std::size_t i = ids.size() - n; i < ids.size(); ++i) c.push_back(competences_[ids[i]]);
  return half_progress(c);
}

double SaggRiac::volume(const Node& n) const {
  double v = 1;
  for (std::size_t j = 0; j < n.lo.size(); ++j) v *= n.hi[j] - n.lo[j];
  return v;
}

int SaggRiac::leaf_of(std::span<const double> goal) const {
  int at = 0;
  while (nodes_[at].split_dim >= 0) {
    const Node& n = nodes_[at];
    at = goal[n.split_dim] >= n.split_value ? n.greater : n.lower;
  }
  return at;
}

void SaggRiac::sample_goal(Random& random, std::vector<double>& goal) {
  // Each leaf's weight is exp(progress * volume / (temperature * max)), the
  // leaves taken in node order. Values, weights and their running sums are
  // cached (index_leaves, leaf_changed, split) and recomputed only where
  // they changed, by the same expressions in the same order: the total and
  // the pick are those of computing everything anew at every draw.
  // The maximum in four independent running maxima (a chain of dependent
  // maxsd was half of a draw's time): the largest value is the same in any
  // order, and a NaN never enters (std::max(m, NaN) is m), as before.
  const std::size_t count = leaves_.size();
  double m[4] = {0, 0, 0, 0};
  std::size_t at = 0;
  for (; at + 4 <= count; at += 4) {
    for (std::size_t j = 0; j < 4; ++j) m[j] = std::max(m[j], leaf_value_[at + j]);
  }
  for (; at < count; ++at) m[0] = std::max(m[0], leaf_value_[at]);
  const double max_v = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
  if (max_v == 0) {
    // Nothing learnt yet anywhere: uniform in the whole box (departure from
    // the library's greedy descent, which favours the upper child on ties).
    random.uniform_in(space_.bounds, goal);
    return;
  }
  const double divisor = params_.temperature * max_v;
  if (divisor != weight_divisor_) {
    for (std::size_t i = 0; i < count; ++i) leaf_weight_[i] = std::exp(leaf_value_[i] / divisor);
    weight_divisor_ = divisor;
    prefix_from_ = 0;
  } else {
    for (int node : stale_) {
      const int p = position_[node];
      if (p < 0) continue;  // split since
      leaf_weight_[p] = std::exp(leaf_value_[p] / divisor);
      prefix_from_ = std::min(prefix_from_, static_cast<std::size_t>(p));
    }
  }
  stale_.clear();
  prefix_.resize(count);
  double total = prefix_from_ == 0 ? 0 : prefix_[prefix_from_ - 1];
  for (std::size_t i = prefix_from_; i < count; ++i) {
    total += leaf_weight_[i];
    prefix_[i] = total;
  }
  prefix_from_ = count;
  double u = random.uniform01() * total;
  std::size_t pick = 0;
  while (pick + 1 < count && u >= leaf_weight_[pick]) u -= leaf_weight_[pick++];
  const Node& leaf = nodes_[leaves_[pick]];
  goal.resize(leaf.lo.size());
  for (std::size_t j = 0; j < leaf.lo.size(); ++j) goal[j] = random.uniform(leaf.lo[j], leaf.hi[j]);
}

void SaggRiac::append(std::span<const double> goal, std::span<const double> reached) {
  goals_.append(goal.data(), goal.size());
  competences_.push_back(sagg_competence(goal, reached));
}

void SaggRiac::update(std::span<const double> goal, std::span<const double> reached,
                      Random& random) {
  append(goal, reached);
  const int leaf = leaf_of(goal);
  Node& n = nodes_[leaf];
  n.goals.push_back(static_cast<std::uint32_t>(competences_.size() - 1));
  n.progress = progress(n.goals);
  leaf_changed(leaf);
  if (static_cast<int>(n.goals.size()) > params_.max_goals_per_leaf &&
      n.depth < params_.max_depth && n.depth < space_.size) {
    split(leaf, random);
  }
}

void SaggRiac::split(int leaf, Random& random) {
  const int dim = nodes_[leaf].depth % space_.size;  // dims cycle by depth
  const std::vector<std::uint32_t> ids = nodes_[leaf].goals;
  std::vector<double> candidates;
  if (static_cast<int>(ids.size()) > params_.random_split_values) {
    double lo = coordinate(ids[0], dim), hi = lo;
    for (std::uint32_t id : ids) {
      lo = std::min(lo, coordinate(id, dim));
      hi = std::max(hi, coordinate(id, dim));
    }
    // Decision: the random values are uniform over the span of the leaf's
    // goals along the split dimension (outside it one side would be empty).
    for (int i = 0; i < params_.random_split_values; ++i) candidates.push_back(random.uniform(lo, hi));
  } else {
    std::vector<double> sorted;
    for (std::uint32_t id : ids) sorted.push_back(coordinate(id, dim));
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i + 1 < sorted.size(); ++i) {
      candidates.push_back(0.5 * (sorted[i] + sorted[i + 1]));
    }
  }
  double best_score = -1, best_value = candidates.empty() ? 0 : candidates[0];
  std::vector<std::uint32_t> lower, greater;
  for (double value : candidates) {
    lower.clear();
    greater.clear();
    for (std::uint32_t id : ids) (coordinate(id, dim) <= value ? lower : greater).push_back(id);
    const double score = double(lower.size()) * double(greater.size()) *
                         std::abs(progress(lower) - progress(greater));
    if (score > best_score) {  // the first that maximises
      best_score = score;
      best_value = value;
    }
  }
  Node low, high;
  low.lo = high.lo = nodes_[leaf].lo;
  low.hi = high.hi = nodes_[leaf].hi;
  low.hi[dim] = best_value;
  high.lo[dim] = best_value;
  low.depth = high.depth = nodes_[leaf].depth + 1;
  // The split keeps the points <= value below; new goals equal to the value
  // go to the greater child (leaf_of): both as docs/model.md §4.3 says.
  for (std::uint32_t id : ids) (coordinate(id, dim) <= best_value ? low : high).goals.push_back(id);
  low.progress = progress(low.goals);
  high.progress = progress(high.goals);
  Node& parent = nodes_[leaf];
  parent.split_dim = dim;
  parent.split_value = best_value;
  parent.goals.clear();
  parent.goals.shrink_to_fit();
  parent.progress = 0;
  parent.lower = static_cast<int>(nodes_.size());
  parent.greater = parent.lower + 1;
  nodes_.push_back(std::move(low));
  nodes_.push_back(std::move(high));
  // The leaf cache: the parent leaves it, the children join at its end
  // (their indices are the largest, so node order is kept).
  const auto p = static_cast<std::size_t>(position_[leaf]);
  leaves_.erase(leaves_.begin() + p);
  leaf_volume_.erase(leaf_volume_.begin() + p);
  leaf_value_.erase(leaf_value_.begin() + p);
  leaf_weight_.erase(leaf_weight_.begin() + p);
  prefix_from_ = std::min(prefix_from_, p);
  position_[leaf] = -1;
  for (std::size_t q = p; q < leaves_.size(); ++q) position_[leaves_[q]] = static_cast<int>(q);
  position_.resize(nodes_.size(), -1);
  for (int child = static_cast<int>(nodes_.size()) - 2; child < static_cast<int>(nodes_.size());
       ++child) {
    position_[child] = static_cast<int>(leaves_.size());
    leaves_.push_back(child);
    leaf_volume_.push_back(volume(nodes_[child]));
    leaf_value_.push_back(nodes_[child].progress * leaf_volume_.back());
    leaf_weight_.push_back(0);
    stale_.push_back(child);
  }
}

void SaggRiac::replay(std::span<const double> goal, std::span<const double> reached) {
  append(goal, reached);
}

void SaggRiac::save(std::ostream& out) const {
  cereal::BinaryOutputArchive ar(out);
  const std::uint64_t count = nodes_.size();
  ar(count);
  for (const Node& n : nodes_) {
    ar(n.lo, n.hi, n.depth, n.split_dim, n.split_value, n.lower, n.greater, n.goals, n.progress);
  }
}

void SaggRiac::load(std::istream& in) {
  cereal::BinaryInputArchive ar(in);
  std::uint64_t count = 0;
  ar(count);
  if (count == 0 || count > (1u << 24)) throw core::InputError("checkpoint: bad SAGG-RIAC tree");
  std::vector<Node> nodes(count);
  for (Node& n : nodes) {
    ar(n.lo, n.hi, n.depth, n.split_dim, n.split_value, n.lower, n.greater, n.goals, n.progress);
    for (std::uint32_t id : n.goals) {
      if (id >= competences_.size()) throw core::InputError("checkpoint: bad SAGG-RIAC goal id");
    }
  }
  nodes_ = std::move(nodes);
  index_leaves();
}

}  // namespace tooluse::learning
