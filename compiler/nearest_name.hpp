// "did you mean 'ab1'?": the name a misspelt one most likely meant, by edit distance.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace anygeo {

// Insertions, deletions, substitutions and swaps of neighbours (Damerau's, restricted), each one.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The nearest of `candidates`, where it is near enough to be a slip of the keys rather than
// another name: a third of the name's letters at most (one in a short name). Ties go to the first.
inline std::optional<std::string> nearest_name(std::string_view wanted, const std::vector<std::string>& candidates) {
  const std::size_t most = std::max<std::size_t>(1, wanted.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = most + 1;
  for (const std::string& c : candidates) {
    if (c == wanted) continue;
    const std::size_t distance = edit_distance(wanted, c);
    if (distance < best_distance && distance < std::max(wanted.size(), c.size())) {
      best = c;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace anygeo
