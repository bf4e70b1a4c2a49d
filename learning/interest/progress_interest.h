#pragma once
// Random goals with progress monitoring, every hierarchical module's interest
// model (docs/model.md §4.3): goals are uniform; after each trial in which the module
// chose the goal, I <- I + (i - I)/win with i from one of two measures, and
// (g, c, r) is stored. i is computed from the store before the append.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/realloc_buffer.h"
#include "learning/interest/interest_model.h"
#include "learning/models/nearest_index.h"
#include "learning/models/space.h"

namespace tooluse::learning {

enum class InterestMeasure {
  progress,   // competence progress against the nearest earlier goal (window 1000)
  deviation,  // |c - mean competence of the 20 nearest goals| (window 200)
};
InterestMeasure parse_interest_measure(std::string_view name);  // InputError lists the known
std::string_view to_string(InterestMeasure m);

class ProgressInterest final : public InterestModel {
 public:
  // `floor`: the deviation measure's competence floor (docs/model.md §4.3);
  // `deviation_k`: the neighbours whose mean competence `deviation` compares
  // with; `local_k`: the neighbours of local_interest().
  ProgressInterest(SpaceDef space, InterestMeasure measure, int window, double floor,
                   int deviation_k = kDeviationNeighbours, int local_k = kLocalNeighbours);

  void sample_goal(Random& random, std::vector<double>& goal) override;
  void update(std::span<const double> goal, std::span<const double> reached,
              Random& random) override;
  double interest() const override { return interest_; }
  double local_interest(std::span<const double> point) const override;
  void replay(std::span<const double> goal, std::span<const double> reached) override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;

  // The instantaneous value i of the next update, from the store as it is.
  double instantaneous(std::span<const double> goal, std::span<const double> reached) const;
  // The competence this measure stores for (goal, reached).
  double competence(std::span<const double> goal, std::span<const double> reached) const;
  std::size_t stored() const { return competences_.size(); }
  double stored_competence(std::size_t i) const { return competences_[i]; }

  // The study's neighbour counts (condition files may set others).
  static constexpr int kDeviationNeighbours = 20;
  static constexpr int kLocalNeighbours = 10;

 private:
  void append(std::span<const double> goal, std::span<const double> reached);
  std::span<const double> reached(std::size_t i) const {
    return {reached_.data() + i * space_.size, std::size_t(space_.size)};
  }
  double mean_of_last(std::size_t n) const;

  SpaceDef space_;
  InterestMeasure measure_;
  int window_;
  double floor_;
  int deviation_k_;
  int local_k_;
  double diagonal_;
  double interest_ = 0;
  NearestIndex goals_;                 // every goal, copies included
  core::ReallocBuffer<double> competences_;  // per goal, this measure's c
  core::ReallocBuffer<double> reached_;      // per goal, flat
  mutable std::vector<Neighbour> scratch_;
  mutable std::vector<double> values_;
};

}  // namespace tooluse::learning
