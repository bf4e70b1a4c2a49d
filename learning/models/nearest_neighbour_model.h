#pragma once
// The nearest-neighbour sensorimotor model (SPEC §4.2): a growing list of
// (x, y) pairs in insertion order. forward(x) is the y of the nearest stored
// x; inverse(y) the x of the nearest stored y (exact copies of that y: the
// tie rule, learning/models/neighbour_ties.h), with Gaussian exploration noise when
// the input is the motor space.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/realloc_buffer.h"
#include "learning/models/input_rows.h"
#include "learning/models/nearest_index.h"
#include "learning/models/neighbour_ties.h"
#include "learning/models/random.h"
#include "learning/models/space.h"

namespace tooluse::learning {

class NearestNeighbourModel {
 public:
  // `explore`: add noise on inverse (only the module whose input is M).
  // `ties`: which copy of the nearest output an inverse takes; `clip_noise`:
  // whether the noisy input is clipped to the input bounds (MotorClip).
  // `inputs`: where the inputs are kept, shared with the other models that
  // read the same space (learning/models/input_rows.h); null: a store of
  // its own.
  NearestNeighbourModel(SpaceDef input, SpaceDef output, bool explore,
                        TieBreaker ties = {NeighbourTies::oldest, 0}, bool clip_noise = true,
                        std::shared_ptr<InputRows> inputs = nullptr);

  // Stores a pair; returns its id (the number of pairs stored before it).
  std::uint32_t update(std::span<const double> x, std::span<const double> y);
  std::size_t size() const { return ys_index_.size(); }

  // The y of the nearest stored x. Requires size() > 0. The x index is
  // built on first use: the learning loop never asks for it.
  std::vector<double> forward(std::span<const double> x) const;
  // Empty model: uniform in the input bounds (one draw per dim). Else the x
  // of the nearest stored y (its copy by the tie rule), plus noise sigma_j = 0.01 (max_j - min_j)
  // per dim in explore mode, clipped to the input bounds unless !clip_noise.
  // Returns the id of the pair whose x was taken, kNoPair for an empty model.
  // `drawn`: the goal was drawn at random, not taken from a store, so the
  // index does not look for it among its points first (the same answer:
  // NearestIndex::nearest_distinct).
  std::uint32_t inverse(std::span<const double> goal, Random& random, std::vector<double>& x,
                        bool drawn = false) const;
  static constexpr std::uint32_t kNoPair = ~std::uint32_t(0);

  // A hierarchy's shortcut (HierarchicalAgent): a module below is asked for
  // an input that the module above stored, which this model stored as an
  // output in the same trial. Its distinct index (output_value()) is then
  // the index's answer, so the inverse needs no lookup: inverse_of_value(v)
  // gives what inverse() of that value gives, draws included, and false
  // (nothing drawn) when the index would not answer from its hash.
  std::uint32_t output_value(std::uint32_t pair) const { return ys_index_.distinct_of(pair); }
  bool inverse_of_value(std::uint32_t value, Random& random, std::vector<double>& x,
                        std::uint32_t& pair) const;
  // Per pair, a value index of the module that produces this model's
  // inputs (the producer's output_value() of the same trial), or kNoLink.
  static constexpr std::uint32_t kNoLink = ~std::uint32_t(0);
  // (Kept only by models that are given links: the others' inputs are
  // motor commands, whose producer is no module.)
  void link_input(std::uint32_t pair, std::uint32_t producer_value) {
    if (links_.size() <= pair) links_.resize(std::size_t(pair) + 1, kNoLink);
    links_[pair] = producer_value;
  }
  std::uint32_t input_link(std::uint32_t pair) const {
    return pair < links_.size() ? links_[pair] : kNoLink;
  }
  // Distance from `point` to the nearest stored y; nullopt when empty.
  std::optional<double> nearest_output_distance(std::span<const double> point) const;

  const SpaceDef& input() const { return input_; }
  const SpaceDef& output() const { return output_; }
  bool explores() const { return explore_; }
  // A view into the store of inputs, which a model sharing it may grow:
  // copy it before another model's update().
  std::span<const double> x(std::size_t i) const {
    return xs_->row(xs_->shared() ? x_rows_[i] : static_cast<std::uint32_t>(i));
  }
  std::vector<double> y(std::size_t i) const {
    return ys_index_.point(static_cast<std::uint32_t>(i));
  }

  static constexpr double kNoiseFraction = 0.01;  // of each input dim's range

 private:
  SpaceDef input_;
  SpaceDef output_;
  bool explore_;
  TieBreaker ties_;
  bool clip_noise_;
  std::shared_ptr<InputRows> xs_;
  core::ReallocBuffer<std::uint32_t> x_rows_;  // a shared store: each pair's row
  core::ReallocBuffer<std::uint32_t> links_;   // per pair up to the last linked, see link_input()
  // inverse()'s end: the x of pair `pair`, plus the noise.
  void take_input(std::uint32_t pair, Random& random, std::vector<double>& out) const;
  // The outputs: the index keeps each distinct value once (and which one
  // each pair has), so the model keeps no copy of its own.
  NearestIndex ys_index_;
  // Lazily caught up with xs_ by forward(); logically const.
  mutable NearestIndex xs_index_;
};

}  // namespace tooluse::learning
