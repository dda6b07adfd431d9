// "Did you mean": the edit distance against brute force over small words, and the hint's rules.
#include "lesplan/core/nearest_name.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

/// The Levenshtein distance by the recursion's definition (exponential: short words only).
std::size_t recursiveDistance(const std::string& a, const std::string& b) {
  if (a.empty()) return b.size();
  if (b.empty()) return a.size();
  const std::string ta = a.substr(1);
  const std::string tb = b.substr(1);
  const std::size_t substitution = recursiveDistance(ta, tb) + (a[0] == b[0] ? 0 : 1);
  return std::min({recursiveDistance(ta, b) + 1, recursiveDistance(a, tb) + 1, substitution});
}

TEST(NearestName, EditDistanceIsTheRecursiveDefinition) {
  const std::vector<std::string> words = {"", "a", "ab", "ba", "abc", "acb", "bca", "aabc", "cab"};
  for (const std::string& a : words) {
    for (const std::string& b : words) {
      EXPECT_EQ(lesplan::editDistance(a, b), recursiveDistance(a, b)) << a << " / " << b;
    }
  }
}

TEST(NearestName, DidYouMeanSuggestsCloseSpellingsOnly) {
  const std::vector<std::string> options = {"--iterations", "--seed", "--sampler"};
  EXPECT_EQ(lesplan::didYouMean("--itrations", options), "; did you mean '--iterations'?");
  EXPECT_EQ(lesplan::didYouMean("--sed", options), "; did you mean '--seed'?");
  EXPECT_EQ(lesplan::didYouMean("--zzzzzzzz", options), "");
  // A word no edit of which keeps a character of it suggests nothing.
  EXPECT_EQ(lesplan::didYouMean("c", {"a", "b"}), "");
  EXPECT_EQ(lesplan::didYouMean("ab", {"a", "b"}), "; did you mean 'a'?");
  EXPECT_EQ(lesplan::didYouMean("x", {}), "");
}

}  // namespace
