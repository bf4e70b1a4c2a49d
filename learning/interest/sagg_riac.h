#pragma once
// SAGG-RIAC (Baranes & Oudeyer 2013), the goals of H0-TR (docs/model.md §4.3): an
// axis-aligned binary tree over the output box whose leaves are sampled by
// their competence progress times their volume.
#include <cstdint>
#include <vector>

#include "core/realloc_buffer.h"
#include "learning/interest/interest_model.h"
#include "learning/models/space.h"

namespace tooluse::learning {

struct SaggRiacParams {
  int max_goals_per_leaf = 100;   // a leaf holding this many splits when one more arrives
  int max_depth = 20;
  int progress_goals = 50;        // progress of a node: its last 50 goals
  int random_split_values = 100;  // candidates when the leaf holds more than this many goals
  double temperature = 0.2;       // leaf weight exp(v / (0.2 max v))
};

class SaggRiac final : public InterestModel {
 public:
  struct Node {
    std::vector<double> lo, hi;          // the node's box
    int depth = 0;
    int split_dim = -1;                  // -1: a leaf
    double split_value = 0;
    int lower = -1, greater = -1;        // children (node indices)
    std::vector<std::uint32_t> goals;    // a leaf's goals, in time order
    double progress = 0;                 // a leaf's, kept current
  };

  explicit SaggRiac(SpaceDef space, SaggRiacParams params = {});

  void sample_goal(Random& random, std::vector<double>& goal) override;
  void update(std::span<const double> goal, std::span<const double> reached,
              Random& random) override;
  void replay(std::span<const double> goal, std::span<const double> reached) override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;

  const std::vector<Node>& nodes() const { return nodes_; }
  std::size_t goals() const { return competences_.size(); }
  double competence(std::size_t i) const { return competences_[i]; }
  // |mean(newer half) - mean(older half)| of the competences of the last
  // `progress_goals` of these goals (time order).
  double progress(const std::vector<std::uint32_t>& ids) const;
  double volume(const Node& n) const;
  int leaf_of(std::span<const double> goal) const;

 private:
  void append(std::span<const double> goal, std::span<const double> reached);
  void split(int leaf, Random& random);
  // The leaf cache below, rebuilt from nodes_ (construction, load).
  void index_leaves();
  // Leaf `node`'s progress changed: its value and weight are stale.
  void leaf_changed(int node);
  double coordinate(std::uint32_t id, int dim) const { return goals_[id * space_.size + dim]; }

  SpaceDef space_;
  SaggRiacParams params_;
  std::vector<Node> nodes_;
  // Every goal, flat, in time order, and its competence exp(-10 |g - r|).
  // They grow for the whole trial (60 MB of H0-TR's 25-D goals at 300 000
  // iterations), so in buffers that grow by moving their pages: a vector
  // copies itself into new pages at each doubling, a page fault per 4 KiB
  // (core/realloc_buffer.h).
  core::ReallocBuffer<double> goals_;
  core::ReallocBuffer<double> competences_;

  // What sample_goal() needs per leaf, in node order (the order it sums
  // and picks in), kept current so that a draw does not recompute every
  // leaf's volume and exponential: each value is computed by the same
  // expression as before, so the sums and the pick are bit-identical.
  std::vector<int> leaves_;           // node indices of the leaves, ascending
  std::vector<int> position_;         // node -> its position in leaves_, -1 if none
  std::vector<double> leaf_volume_;   // volume(node), fixed for a leaf
  std::vector<double> leaf_value_;    // progress * volume
  std::vector<double> leaf_weight_;   // exp(value / weight_divisor_)
  std::vector<double> prefix_;        // running sums of leaf_weight_, in order
  double weight_divisor_ = 0;         // temperature * the largest leaf value; 0: none yet
  std::size_t prefix_from_ = 0;       // prefix_ is valid below this position
  std::vector<int> stale_;            // leaves (node indices) whose weight is stale
  mutable std::vector<double> progress_scratch_;
};

}  // namespace tooluse::learning
