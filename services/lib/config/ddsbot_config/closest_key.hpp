// Spelling suggestions for unknown configuration keys ("did you mean ...?").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ddsbot::config {

// Optimal string alignment distance: Levenshtein plus adjacent transpositions,
// because swapped letters ("mdoe") are the most common key typo.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `key`, if it is close enough to be a plausible typo.
// The allowed distance grows with the key's length (1 for keys of up to 5
// characters, at most 3) so that short keys do not get absurd suggestions.
// Ties go to the earliest candidate, which keeps the suggestion deterministic.
std::optional<std::string> closest_key(const std::string& key,
                                       const std::vector<std::string>& candidates);

// How many distances this thread has computed: the work behind unknown-key
// suggestions, which the tests count (a count holds on a busy machine, where
// a time does not) to show it grows linearly with the keys.
std::size_t edit_distances_computed();

}  // namespace ddsbot::config
