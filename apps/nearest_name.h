#pragma once
// The known name nearest to a misspelt one, for "did you mean ...?": the
// edit distance counts an insertion, a deletion, a substitution and the
// swap of two neighbouring characters (the commonest typo) as one edit each.
#include <string>
#include <string_view>
#include <vector>

namespace tooluse::apps {

// Edits from `a` to `b` (optimal string alignment distance).
int edit_distance(std::string_view a, std::string_view b);

// The name of `names` nearest to `word`, compared without their leading
// dashes (so "-seed" finds "--seed"); empty if none is near enough to be a
// likely typo: at most one edit in four characters, and fewer edits than
// half the word (so "-x" suggests nothing). Ties: the first of `names`.
std::string nearest_name(std::string_view word, const std::vector<std::string>& names);

}  // namespace tooluse::apps
