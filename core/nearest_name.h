#pragma once
// The known name nearest to a misspelt one, for "did you mean ...?" hints in
// messages about unknown keys and names: by edit distance (insertions,
// deletions, substitutions and swaps of two neighbours), and only when it is
// near enough to be a slip rather than another word.
#include <span>
#include <string>
#include <string_view>

namespace tooluse::core {

// Optimal-string-alignment distance between a and b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The nearest of `known` to `name` (the first of equals), or "" when none is
// within max(1, |name| / 3) edits.
std::string nearest_name(std::string_view name, std::span<const std::string> known);
std::string nearest_name(std::string_view name, std::span<const std::string_view> known);

// " (did you mean 'x'?)" for the nearest known name, or "".
std::string did_you_mean(std::string_view name, std::span<const std::string> known);

}  // namespace tooluse::core
