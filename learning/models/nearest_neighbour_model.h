#pragma once
// The nearest-neighbour sensorimotor model (docs/model.md §4.2): a growing list of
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
  // `producer_pair`: in a model that reads its inputs from a producer
  // (read_inputs_from()), the producer's pair of the same trial, whose
  // output is this x; kNoPair when the producer did not learn from it.
  std::uint32_t update(std::span<const double> x, std::span<const double> y,
                       std::uint32_t producer_pair = kNoPair);
  std::size_t size() const { return ys_index_.size(); }

  // The y of the nearest stored x. Requires size() > 0. The x index is
  // built on first use: the learning loop never asks for it.
  std::vector<double> forward(std::span<const double> x) const;
  // Empty model: uniform in the input bounds (one draw per dim). Else the x
  // of the nearest stored y (its copy by the tie rule), plus noise sigma_j =
  // noise_fraction() (max_j - min_j) per dim in explore mode, clipped to the
  // input bounds unless !clip_noise.
  // Returns the id of the pair whose x was taken, kNoPair for an empty model.
  // `drawn`: the goal was drawn at random, not taken from a store, so the
  // index does not look for it among its points first (the same answer:
  // NearestIndex::nearest_distinct).
  std::uint32_t inverse(std::span<const double> goal, Random& random, std::vector<double>& x,
                        bool drawn = false) const;
  static constexpr std::uint32_t kNoPair = ~std::uint32_t(0);
  // inverse() in its two steps: the pair whose x it takes (kNoPair for an
  // empty model; draws nothing), then that x with the noise (or, for
  // kNoPair, the uniform input). A hierarchy takes the x only where it is
  // needed (HierarchicalAgent::produce()).
  std::uint32_t inverse_pair(std::span<const double> goal, bool drawn = false) const;
  void take_input(std::uint32_t pair, Random& random, std::vector<double>& out) const;

  // A hierarchy's shortcut (HierarchicalAgent): a module below is asked for
  // an input that the module above stored, which this model stored as an
  // output in the same trial. Its distinct index (output_value()) is then
  // the index's answer, so the inverse needs no lookup: inverse_of_value(v)
  // gives what inverse() of that value gives, draws included, and false
  // (nothing drawn) when the index would not answer from its hash.
  std::uint32_t output_value(std::uint32_t pair) const { return ys_index_.distinct_of(pair); }
  bool inverse_of_value(std::uint32_t value, Random& random, std::vector<double>& x,
                        std::uint32_t& pair) const;
  // Its first step: the pair, without the x (draws nothing).
  bool inverse_pair_of_value(std::uint32_t value, std::uint32_t& pair) const;
  // Distinct output `value`'s values, bit for bit as first stored, into out.
  void output_of_value(std::uint32_t value, std::vector<double>& out) const;

  // A hierarchy's inputs (HierarchicalAgent): the module whose outputs are
  // this model's inputs, when a single one is. Each pair whose x that
  // module stored, bit for bit, as its output of the same trial is then
  // read from it rather than kept twice: H1's mod2 and mod5 take their hand
  // values from mod1, mod3 and mod6 their stick values from mod2 and mod5
  // (31 MB of H1's peak of 176 MB at 300 000 iterations). Set before the
  // first update.
  void read_inputs_from(const NearestNeighbourModel& producer);
  // Per pair, the producer's value index of its input (the producer's
  // output_value() of the same trial), or kNoLink: the pairs whose x is
  // read from the producer.
  static constexpr std::uint32_t kNoLink = ~std::uint32_t(0);
  std::uint32_t input_link(std::uint32_t pair) const {
    if (!producer_) return kNoLink;
    const std::uint32_t r = x_rows_[pair];
    return r & kFromProducer ? r & ~kFromProducer : kNoLink;
  }
  // Distance from `point` to the nearest stored y; nullopt when empty.
  std::optional<double> nearest_output_distance(std::span<const double> point) const;

  const SpaceDef& input() const { return input_; }
  const SpaceDef& output() const { return output_; }
  bool explores() const { return explore_; }
  // Pair i's input, put together from where it is kept.
  std::vector<double> x(std::size_t i) const {
    std::vector<double> out;
    input_of(static_cast<std::uint32_t>(i), out);
    return out;
  }
  std::vector<double> y(std::size_t i) const {
    return ys_index_.point(static_cast<std::uint32_t>(i));
  }

  // The exploration noise's sigma as a fraction of each input dim's range:
  // the study's 0.01 unless a condition sets its own (before the first inverse).
  static constexpr double kNoiseFraction = 0.01;
  double noise_fraction() const { return noise_fraction_; }
  void set_noise_fraction(double fraction) { noise_fraction_ = fraction; }

 private:
  SpaceDef input_;
  SpaceDef output_;
  bool explore_;
  TieBreaker ties_;
  bool clip_noise_;
  double noise_fraction_ = kNoiseFraction;
  std::shared_ptr<InputRows> xs_;
  const NearestNeighbourModel* producer_ = nullptr;  // read_inputs_from()
  // Where each pair's input is, when xs_ is shared or there is a producer
  // (otherwise pair i is row i of xs_): a row of xs_, or kFromProducer | the
  // producer's value index.
  static constexpr std::uint32_t kFromProducer = 1u << 31;
  core::ReallocBuffer<std::uint32_t> x_rows_;
  void input_of(std::uint32_t pair, std::vector<double>& out) const;
  std::vector<double> produced_;  // update()'s room for the producer's value
  // The outputs: the index keeps each distinct value once (and which one
  // each pair has), so the model keeps no copy of its own.
  NearestIndex ys_index_;
  // Lazily caught up with xs_ by forward(); logically const.
  mutable NearestIndex xs_index_;
};

}  // namespace tooluse::learning
