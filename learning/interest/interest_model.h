#pragma once
// What a module's interest model does (Explauto's vocabulary): sample a goal
// in the output space, learn from (goal, reached), report an interest.
#include <iosfwd>
#include <span>
#include <vector>

#include "learning/models/random.h"

namespace tooluse::learning {

class InterestModel {
 public:
  virtual ~InterestModel() = default;
  virtual void sample_goal(Random& random, std::vector<double>& goal) = 0;
  // After a trial in which this module chose `goal`; some models draw here
  // (SAGG-RIAC's split values).
  virtual void update(std::span<const double> goal, std::span<const double> reached,
                      Random& random) = 0;
  // The module's interest I, read by the module choice (docs/model.md §4.4).
  virtual double interest() const { return 0; }
  // Interest around a point, over this module's own goals (docs/model.md §4.3).
  virtual double local_interest(std::span<const double> /*point*/) const { return 0; }

  // Resuming (docs/model.md §7): the stores of goals are rebuilt from the run's
  // dataset log by replay(), which appends as update() did without the
  // derived state; save()/load() carry the derived state (I, the tree).
  virtual void replay(std::span<const double> goal, std::span<const double> reached) = 0;
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;
};

}  // namespace tooluse::learning
