#include "learning/models/neighbour_ties.h"

#include <algorithm>
#include <array>

#include "core/named_values.h"
#include "learning/models/random.h"

namespace tooluse::learning {

namespace {

constexpr std::array<core::NamedValue<NeighbourTies>, 2> kNames = {{
    {"oldest", NeighbourTies::oldest},
    {"rebuild", NeighbourTies::rebuild},
}};

// Uniform in [0, n) from 64 random bits (the bias of the remainder is below
// n / 2^64: nothing at these sizes).
std::size_t below(std::uint64_t bits, std::size_t n) { return static_cast<std::size_t>(bits % n); }

}  // namespace

NeighbourTies parse_neighbour_ties(std::string_view name) {
  return core::parse_named<NeighbourTies>(kNames, name, "neighbour tie rule");
}

std::string_view to_string(NeighbourTies t) { return core::name_of<NeighbourTies>(kNames, t); }

std::uint32_t TieBreaker::choose(std::span<const std::uint32_t> copies, std::size_t size,
                                 std::uint32_t value) const {
  if (rule_ == NeighbourTies::oldest || copies.size() == 1) return copies.front();
  // Points 0..rebuilt-1 are in the main tree: 200 * floor((size - 1) / 200).
  const std::size_t rebuilt = size == 0 ? 0 : kRebuildEvery * ((size - 1) / kRebuildEvery);
  const std::size_t in_main = static_cast<std::size_t>(
      std::lower_bound(copies.begin(), copies.end(), rebuilt) - copies.begin());
  // In the main tree: fixed between rebuilds. Only among the newest: the
  // small tree is rebuilt at every insertion, so is the choice.
  const std::uint64_t epoch = in_main > 0 ? 2 * rebuilt : 2 * size + 1;
  const std::uint64_t bits = mix_seed(mix_seed(seed_, epoch), value);
  const std::size_t n = in_main > 0 ? in_main : copies.size();
  return copies[below(bits, n)];
}

}  // namespace tooluse::learning
