#pragma once
// A TOML document's values in a canonical text, one "dotted.key = value" a
// line, keys in sorted order, numbers in their shortest exact form (an
// integer and the float of the same value read alike, as TableReader reads
// them). Comments, spacing, key order and number spelling do not change it;
// any value that a reader could see differently does. A resume snapshot
// records it, so that a profile edited between a run and its resume is
// refused with the keys that changed (docs/reliability.md).
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace tooluse::core {

std::string canonical_toml(const toml::table& document);

// The same values as a JSON object (tables as objects, every number a
// double, dates and times as TOML spells them): what a run folder records of
// its profile, so that the folder alone says which environment it ran.
nlohmann::json canonical_json(const toml::table& document);

// The lines of `before` and `after` (two canonical texts) that differ, as
// "key: was X, now Y" / "key: added (Y)" / "key: removed (was X)", in key
// order; empty when they are equal.
std::vector<std::string> canonical_differences(const std::string& before,
                                               const std::string& after);

}  // namespace tooluse::core
