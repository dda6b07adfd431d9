#include "lesplan/core/nearest_name.h"

#include <algorithm>

namespace lesplan {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearestName(const std::string& word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t maxDistance) {
  std::optional<std::string> best;
  std::size_t bestDistance = maxDistance;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < bestDistance || (d == bestDistance && !best)) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

std::size_t typoDistance(const std::string& word) {
  return std::max<std::size_t>(2, word.size() / 3);
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  // Fewer edits than the word has characters: a name that keeps none of it is no spelling of it.
  const std::size_t within = std::min(typoDistance(word), word.empty() ? 0 : word.size() - 1);
  const std::optional<std::string> near = nearestName(word, candidates, within);
  return near ? "; did you mean '" + *near + "'?" : "";
}

}  // namespace lesplan
