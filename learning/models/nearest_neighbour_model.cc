#include "learning/models/nearest_neighbour_model.h"

#include <cassert>
#include <cmath>

namespace tooluse::learning {

NearestNeighbourModel::NearestNeighbourModel(SpaceDef input, SpaceDef output, bool explore,
                                             TieBreaker ties, bool clip_noise,
                                             std::shared_ptr<InputRows> inputs)
    : input_(std::move(input)),
      output_(std::move(output)),
      explore_(explore),
      ties_(ties),
      clip_noise_(clip_noise),
      xs_(inputs ? std::move(inputs) : std::make_shared<InputRows>(input_.size, false)),
      ys_index_(output_.size, true, ties.rule() != NeighbourTies::oldest),
      xs_index_(input_.size, true) {
  assert(xs_->dims() == input_.size);
}

std::uint32_t NearestNeighbourModel::update(std::span<const double> x,
                                            std::span<const double> y) {
  assert(static_cast<int>(x.size()) == input_.size && static_cast<int>(y.size()) == output_.size);
  const std::uint32_t row = xs_->add(x);
  if (xs_->shared()) x_rows_.push_back(row);
  return ys_index_.add(y);
}

std::vector<double> NearestNeighbourModel::forward(std::span<const double> x_query) const {
  assert(size() > 0);
  while (xs_index_.size() < size()) xs_index_.add(x(xs_index_.size()));
  return y(xs_index_.nearest(x_query).id);
}

std::uint32_t NearestNeighbourModel::inverse(std::span<const double> goal, Random& random,
                                             std::vector<double>& out, bool drawn) const {
  if (size() == 0) {
    random.uniform_in(input_.bounds, out);
    return kNoPair;
  }
  const Neighbour n = ys_index_.nearest_distinct(goal, /*may_be_stored=*/!drawn);
  const std::uint32_t pair = ties_.choose(ys_index_.copies(n.id), size(), n.id);
  take_input(pair, random, out);
  return pair;
}

bool NearestNeighbourModel::inverse_of_value(std::uint32_t value, Random& random,
                                             std::vector<double>& out,
                                             std::uint32_t& pair) const {
  // inverse() of a stored value: nearest_distinct() finds it in the hash
  // when hash_answers(), and otherwise searches; only the first is sure to
  // give `value` back.
  if (!ys_index_.hash_answers()) return false;
  assert(value < ys_index_.distinct());
  pair = ties_.choose(ys_index_.copies(value), size(), value);
  take_input(pair, random, out);
  return true;
}

void NearestNeighbourModel::take_input(std::uint32_t pair, Random& random,
                                       std::vector<double>& out) const {
  std::span<const double> best = x(pair);
  out.assign(best.begin(), best.end());
  if (!explore_) return;
  for (int j = 0; j < input_.size; ++j) {
    const sim::Interval& b = input_.bounds[j];
    out[j] += kNoiseFraction * b.width() * random.normal();
    if (clip_noise_) out[j] = b.clip(out[j]);
  }
}

std::optional<double> NearestNeighbourModel::nearest_output_distance(
    std::span<const double> point) const {
  if (size() == 0) return std::nullopt;
  return std::sqrt(ys_index_.nearest(point).squared_distance);
}

}  // namespace tooluse::learning
