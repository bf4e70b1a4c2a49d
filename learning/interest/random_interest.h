#pragma once
// Random goals: uniform in the output bounds, nothing learnt (docs/model.md §4.3;
// the goals of H0-GB, where nothing reads an interest).
#include "learning/interest/interest_model.h"
#include "learning/models/space.h"

namespace tooluse::learning {

class RandomInterest final : public InterestModel {
 public:
  explicit RandomInterest(SpaceDef space) : space_(std::move(space)) {}
  void sample_goal(Random& random, std::vector<double>& goal) override;
  void update(std::span<const double>, std::span<const double>, Random&) override {}
  void replay(std::span<const double>, std::span<const double>) override {}
  void save(std::ostream&) const override {}
  void load(std::istream&) override {}

 private:
  SpaceDef space_;
};

}  // namespace tooluse::learning
