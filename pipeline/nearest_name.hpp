// "Did you mean": the known name closest to a misspelt one, so that a typo in a command, an
// option, a built-in motion or a model name is answered with the right spelling instead of
// a generic parse error or "no such file".
//
// Closeness is the optimal-string-alignment edit distance (insertions, deletions,
// substitutions and swaps of two neighbouring letters, each 1; case ignored): "slove" is 1
// from "solve", "chek" 1 from "check". A name further than about a third of its length from
// every candidate has no suggestion: nothing is better than a wrong guess.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace girdle::pipeline {

/// Optimal-string-alignment distance between `a` and `b`, ignoring case.
std::size_t editDistance(const std::string& a, const std::string& b);

/// The candidate nearest to `given` if it is close enough to be a likely typo (ties: the first).
std::optional<std::string> nearestName(const std::string& given, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for the nearest candidate, or "" when none is close.
std::string didYouMean(const std::string& given, const std::vector<std::string>& candidates);

/// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);

}  // namespace girdle::pipeline
