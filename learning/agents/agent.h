#pragma once
// An agent (Explauto's vocabulary): produce() a motor command, perceive()
// the outcome. One iteration is produce -> execute -> perceive (docs/model.md §4.7).
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "learning/models/random.h"

namespace tooluse::learning {

// What produce() decided; also one record of the dataset log.
struct Production {
  std::vector<double> motor;       // the command to execute, in [-1,1]^dims
  int babbling = -1;               // babbling module index; -1 = motor babbling
  std::vector<double> goal;        // its goal (empty for motor babbling)
  // Where several modules produce the input of a module on the chain (in
  // the study: mod3 and mod6, S_Object; the tool), which of them, as an
  // index into its producers (0 = mod3, stick 1); -1 no choice.
  int choice = -1;
  std::vector<double> choice_point;  // the point it was chosen for
};

class Agent {
 public:
  virtual ~Agent() = default;
  // `bootstrap`: random motor babbling, no goal.
  virtual void produce(bool bootstrap, Random& random, Production& out) = 0;
  // Learning bottom-up, then the babbling module's interest update.
  virtual void perceive(const Production& p, std::span<const double> sensory, bool bootstrap,
                        Random& random) = 0;
  // Resuming: the same learning as perceive() without the interest's derived
  // state, which load() restores.
  virtual void replay(const Production& p, std::span<const double> sensory, bool bootstrap) = 0;
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;

  // Module names and their interests (empty for flat agents: no interest).
  virtual std::vector<std::string> module_names() const = 0;
  virtual void interests(std::vector<double>& out) const = 0;
  // Which modules learnt from the last perceive()/replay(), bit k = module k.
  virtual std::uint32_t learners() const = 0;
};

}  // namespace tooluse::learning
