#pragma once
// How an argmax choice breaks exact ties: the module choice by
// epsilon-greedy (docs/model.md §4.4) and the tool choice by competence or local
// interest (docs/model.md §4.5). Ties are common: every interest is 0 when the main
// iterations start, and both tool modules are equally far from a goal while
// neither has moved the sphere.
// - `random`: uniform among the tied (one draw), as first specified;
// - `first`: the first in the architecture's order (mod1 before mod2 ...,
//   stick 1's mod3 before stick 2's mod6), no draw. The authors' code took
//   Python's max / numpy's argmax over Python 2 dicts and sets of the names
//   "mod1".."mod6", whose string hashes put them in numeric order.
#include <string_view>

namespace tooluse::learning {

enum class ChoiceTies { random, first };
ChoiceTies parse_choice_ties(std::string_view name);  // InputError lists the known
std::string_view to_string(ChoiceTies t);

}  // namespace tooluse::learning
