#pragma once
// Command lines shown to users and written into scripts: each word quoted
// for bash only when it needs it, so that a path with a space or a quote
// survives copy and paste.
#include <string>
#include <vector>

namespace tooluse::apps {

// `word` bare if it holds only [A-Za-z0-9_./:=,+@%-] and is not empty, else in
// single quotes with each ' written as '\''.
std::string shell_quote(const std::string& word);
// The words quoted and joined by spaces.
std::string shell_join(const std::vector<std::string>& words);

}  // namespace tooluse::apps
