#include "core/nearest_name.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace tooluse::core {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: the swap looks two rows back.
  std::vector<std::size_t> back2(b.size() + 1), back(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) back[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({back[j] + 1, row[j - 1] + 1, back[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], back2[j - 2] + 1);
      }
    }
    back2.swap(back);
    back.swap(row);
  }
  return back[b.size()];
}

namespace {

std::string_view without_dashes(std::string_view s) {
  return s.substr(std::min(s.find_first_not_of('-'), s.size()));
}

}  // namespace

std::string nearest_name(std::string_view name, std::span<const std::string> known) {
  const std::string_view bare = without_dashes(name);
  const std::size_t size = bare.size();
  const std::size_t allowed = std::max<std::size_t>(1, size / 4);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(bare, without_dashes(k));
    if (d <= allowed && 2 * d < size && d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, std::span<const std::string> known) {
  const std::string n = nearest_name(name, known);
  return n.empty() ? "" : " (did you mean '" + n + "'?)";
}

}  // namespace tooluse::core
