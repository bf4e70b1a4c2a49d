#pragma once
// The known name nearest to a misspelt one, for "did you mean ...?" hints in
// messages about unknown keys of a file and unknown options of a command:
// by edit distance (an insertion, a deletion, a substitution and the swap of
// two neighbouring characters, the commonest typo, count one edit each),
// and only when it is near enough to be a slip rather than another word.
#include <span>
#include <string>
#include <string_view>

namespace tooluse::core {

// Edits from `a` to `b` (optimal string alignment distance).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The name of `known` nearest to `name`, compared without leading dashes
// (so "-seed" finds "--seed"); "" if none is near enough to be a likely
// typo: at most one edit in four characters, and fewer edits than half the
// name (so "-x" suggests nothing). Ties: the first of `known`.
std::string nearest_name(std::string_view name, std::span<const std::string> known);

// " (did you mean 'x'?)" for the nearest known name, or "".
std::string did_you_mean(std::string_view name, std::span<const std::string> known);

}  // namespace tooluse::core
