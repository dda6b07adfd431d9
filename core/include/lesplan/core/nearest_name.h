#pragma once
/// @file nearest_name.h
/// "Did you mean" suggestions for misspelt names (commands, keys).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace lesplan {

/// The Levenshtein distance between `a` and `b` (insertions, deletions, substitutions).
[[nodiscard]] std::size_t editDistance(const std::string& a, const std::string& b);

/// The first of `candidates` at the least edit distance from `word`, provided that distance is
/// at most `maxDistance`; nullopt when `candidates` is empty or none is that close.
[[nodiscard]] std::optional<std::string> nearestName(const std::string& word,
                                                     const std::vector<std::string>& candidates,
                                                     std::size_t maxDistance);

/// The distance within which a misspelling of `word` is suggested a name: a third of its length,
/// at least 2 (so "wrold" suggests "world", "foo" suggests nothing among long names).
[[nodiscard]] std::size_t typoDistance(const std::string& word);

/// The hint of an error about the unknown name `word`: "; did you mean 'x'?" with x the
/// nearestName() of `candidates` within typoDistance(word) and fewer edits than `word` has
/// characters (so "c" suggests nothing among "a", "b"), or "" when none is that close.
[[nodiscard]] std::string didYouMean(const std::string& word,
                                     const std::vector<std::string>& candidates);

}  // namespace lesplan
