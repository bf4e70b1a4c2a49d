#pragma once
// Which of several modules that produce the same space gets a goal in it
// (docs/model.md §4.5: in the study, mod3 (stick 1) or mod6 (stick 2) for an
// S_Object point). The rule is the architecture file's `[choice]`, or the
// condition's `choice`.
#include <span>
#include <string_view>
#include <vector>

#include "learning/agents/choice_ties.h"
#include "learning/agents/module.h"
#include "learning/models/random.h"

namespace tooluse::learning {

enum class ProducerChoice {
  interest,         // eps random, else the largest local interest around the point
  competence,       // the largest -(distance to the nearest outcome), no random choice
  global_interest,  // eps random, else epsilon-prop (docs/model.md §4.4) on the modules' interests
  random,           // uniform
};
ProducerChoice parse_producer_choice(std::string_view name);  // InputError lists the known
std::string_view to_string(ProducerChoice c);

inline constexpr double kProducerEpsilon = 0.1;  // the study's (docs/model.md §4.5)

// Returns an index into `candidates` (at least two). Draw order: by
// interest one u in [0,1), then an index if random or tied (ties broken by
// `ties`); by competence an index only on a tie broken at random; by global
// interest one u, then an index if random, else choose_module's
// epsilon-prop draws (with `epsilon` too); random: one index. A module with
// no data has competence -infinity.
//
// `global_interest` is the authors' H-RGB-P-AMB-PGITC: their "interest_prop"
// child choice with "global" interest draws a random child with
// probability 0.1, else calls prop_choice(interests, eps=0.1), which is
// epsilon-prop (a second epsilon: a random child in 0.19 of the choices).
int choose_producer(ProducerChoice choice, double epsilon, ChoiceTies ties,
                    std::span<const Module* const> candidates, std::span<const double> point,
                    Random& random);

}  // namespace tooluse::learning
