#pragma once
// Which stored pair a nearest-neighbour inverse returns when the nearest
// stored output has exact copies (docs/model.md §4.2). Before anything has moved,
// most stored outcomes are copies of a rest value (the sphere at (0, 1.2),
// a stick at rest, "no box, distance 0.3"), so this rule decides which old
// movement every goal in such a space replays.
//
// - `oldest`: the first copy (as first specified): every such inverse
//   replays one early movement. This is what the authors' January runs did
//   in effect: their sliding-midpoint tree (explauto bc85484) returns the
//   first copy in 74-98 % of exact ties (scripts/kdtree-ties,
//   docs/fidelity.md §2.1).
// - `rebuild`: the hypothesis this rule was built to test. Their BufferedDataset
//   (explauto divavrep, "provide models dependency code", 2dff228) keeps a
//   scipy k-d tree over all points but the newest, rebuilt each time 200
//   new points have arrived, and a small tree over those newest points,
//   rebuilt at every insertion; the main tree wins exact ties against the
//   small one. A k-d tree returns one copy of a repeated value (the first
//   it meets in its leaf order), the same until it is rebuilt; a balanced
//   tree's choice is spread over the copies. So here: among the copies stored before the last rebuild (every
//   kRebuildEvery points), one drawn uniformly, fixed until the next
//   rebuild; a value with no copy there draws among its newest copies anew
//   at every insertion. The draw is a hash of the trial's seed, the model,
//   the rebuild and the value: deterministic, no draw from the trial's
//   random stream, nothing to save for a resume.
// Ties between distinct points at exactly equal distances are not spread:
// the first seen wins, under either rule.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace tooluse::learning {

enum class NeighbourTies { oldest, rebuild };
NeighbourTies parse_neighbour_ties(std::string_view name);  // InputError lists the known
std::string_view to_string(NeighbourTies t);

class TieBreaker {
 public:
  static constexpr std::size_t kRebuildEvery = 200;  // the authors' buffer size (2dff228)

  TieBreaker(NeighbourTies rule, std::uint64_t seed) : rule_(rule), seed_(seed) {}
  NeighbourTies rule() const { return rule_; }

  // `copies`: the ids of the copies of the nearest value, ascending, at
  // least one; `size`: how many pairs the model holds; `value`: the value's
  // index among the model's distinct outputs.
  std::uint32_t choose(std::span<const std::uint32_t> copies, std::size_t size,
                       std::uint32_t value) const;

 private:
  NeighbourTies rule_;
  std::uint64_t seed_;
};

}  // namespace tooluse::learning
