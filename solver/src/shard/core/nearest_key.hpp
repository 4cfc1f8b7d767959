#pragma once
// Edit distance between keys, to suggest the key (or name) a user most likely meant to type.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace shard {

/// Optimal string alignment distance (restricted Damerau-Levenshtein): the fewest single-character
/// insertions, deletions, substitutions and transpositions of two adjacent characters that turn a
/// into b, editing no substring twice. "densty" -> "density" is 1, "desnity" -> "density" is 1.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to key by edit_distance, if it is close enough to be a likely typo:
/// distance <= 2 or <= a third of the longer of the two lengths, and shorter than key itself (so
/// that "ab" never suggests an unrelated "cd"). nullopt when none is; ties go to the first.
std::optional<std::string> nearest_key(std::string_view key,
                                       std::span<const std::string_view> candidates);

}  // namespace shard
