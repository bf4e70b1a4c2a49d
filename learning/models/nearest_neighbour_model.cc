#include "learning/models/nearest_neighbour_model.h"

#include <cassert>
#include <cmath>
#include <cstring>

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

void NearestNeighbourModel::read_inputs_from(const NearestNeighbourModel& producer) {
  assert(size() == 0 && producer.output().size == input_.size && &producer != this);
  producer_ = &producer;
}

std::uint32_t NearestNeighbourModel::update(std::span<const double> x, std::span<const double> y,
                                            std::uint32_t producer_pair) {
  assert(static_cast<int>(x.size()) == input_.size && static_cast<int>(y.size()) == output_.size);
  assert(producer_pair == kNoPair || producer_);
  const std::uint32_t pair = ys_index_.add(y);
  assert(pair < kFromProducer);  // input_of() reads the flag off any pair
  if (producer_pair != kNoPair) {
    // The producer keeps the first copy of each distinct value: equal to x,
    // but maybe not bit for bit (0.0 and -0.0 are one value there), and a
    // model gives back exactly the input it was given.
    const std::uint32_t value = producer_->output_value(producer_pair);
    producer_->output_of_value(value, produced_);
    assert(value < kFromProducer);
    if (std::memcmp(produced_.data(), x.data(), x.size_bytes()) == 0) {
      x_rows_.push_back(kFromProducer | value);
      return pair;
    }
  }
  const std::uint32_t row = xs_->add(x);
  assert(row < kFromProducer);
  if (xs_->shared() || producer_) x_rows_.push_back(row);
  return pair;
}

void NearestNeighbourModel::input_of(std::uint32_t pair, std::vector<double>& out) const {
  const std::uint32_t r = xs_->shared() || producer_ ? x_rows_[pair] : pair;
  if (r & kFromProducer) {
    producer_->output_of_value(r & ~kFromProducer, out);
    return;
  }
  const std::span<const double> row = xs_->row(r);
  out.assign(row.begin(), row.end());
}

void NearestNeighbourModel::output_of_value(std::uint32_t value, std::vector<double>& out) const {
  out.resize(static_cast<std::size_t>(output_.size));
  ys_index_.distinct_point(value, out.data());
}

std::vector<double> NearestNeighbourModel::forward(std::span<const double> x_query) const {
  assert(size() > 0);
  std::vector<double> xi;
  while (xs_index_.size() < size()) {
    input_of(static_cast<std::uint32_t>(xs_index_.size()), xi);
    xs_index_.add(xi);
  }
  return y(xs_index_.nearest(x_query).id);
}

std::uint32_t NearestNeighbourModel::inverse(std::span<const double> goal, Random& random,
                                             std::vector<double>& out, bool drawn) const {
  const std::uint32_t pair = inverse_pair(goal, drawn);
  take_input(pair, random, out);
  return pair;
}

std::uint32_t NearestNeighbourModel::inverse_pair(std::span<const double> goal,
                                                  bool drawn) const {
  if (size() == 0) return kNoPair;
  const Neighbour n = ys_index_.nearest_distinct(goal, /*may_be_stored=*/!drawn);
  return ties_.choose(ys_index_.copies(n.id), size(), n.id);
}

bool NearestNeighbourModel::inverse_of_value(std::uint32_t value, Random& random,
                                             std::vector<double>& out,
                                             std::uint32_t& pair) const {
  if (!inverse_pair_of_value(value, pair)) return false;
  take_input(pair, random, out);
  return true;
}

bool NearestNeighbourModel::inverse_pair_of_value(std::uint32_t value,
                                                  std::uint32_t& pair) const {
  // inverse() of a stored value: nearest_distinct() finds it in the hash
  // when hash_answers(), and otherwise searches; only the first is sure to
  // give `value` back.
  if (!ys_index_.hash_answers()) return false;
  assert(value < ys_index_.distinct());
  pair = ties_.choose(ys_index_.copies(value), size(), value);
  return true;
}

void NearestNeighbourModel::take_input(std::uint32_t pair, Random& random,
                                       std::vector<double>& out) const {
  if (pair == kNoPair) {
    random.uniform_in(input_.bounds, out);
    return;
  }
  input_of(pair, out);
  if (!explore_) return;
  for (int j = 0; j < input_.size; ++j) {
    const sim::Interval& b = input_.bounds[j];
    out[j] += noise_fraction_ * b.width() * random.normal();
    if (clip_noise_) out[j] = b.clip(out[j]);
  }
}

std::optional<double> NearestNeighbourModel::nearest_output_distance(
    std::span<const double> point) const {
  if (size() == 0) return std::nullopt;
  return std::sqrt(ys_index_.nearest(point).squared_distance);
}

}  // namespace tooluse::learning
