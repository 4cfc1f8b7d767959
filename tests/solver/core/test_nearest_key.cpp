// Edit distance and the nearest-key suggestion behind "did you mean ...?" in case-file messages.

#include "shard/core/nearest_key.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string_view>

namespace shard {
namespace {

TEST(NearestKey, EditDistanceOfEmptyAndEqualStrings) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("density", "density"), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "gamma"), 5u);
}

TEST(NearestKey, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // two substitutions, one insertion
  EXPECT_EQ(edit_distance("densty", "density"), 1u);  // one insertion
  EXPECT_EQ(edit_distance("gammma", "gamma"), 1u);    // one deletion
  EXPECT_EQ(edit_distance("kernal", "kernel"), 1u);   // one substitution
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(NearestKey, EditDistanceCountsAnAdjacentTranspositionAsOne) {
  EXPECT_EQ(edit_distance("ca", "ac"), 1u);
  EXPECT_EQ(edit_distance("desnity", "density"), 1u);
  EXPECT_EQ(edit_distance("dimesnion", "dimension"), 1u);
  // Plain Levenshtein would give 2 for each of these.
  EXPECT_EQ(edit_distance("alpah", "alpha"), 1u);
}

TEST(NearestKey, EditDistanceIsTheOptimalStringAlignmentOne) {
  // No substring is edited twice: "ca" -> "abc" is 3 (true Damerau-Levenshtein gives 2).
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);
}

TEST(NearestKey, EditDistanceIsSymmetric) {
  EXPECT_EQ(edit_distance("spacing", "pacings"), edit_distance("pacings", "spacing"));
  EXPECT_EQ(edit_distance("end_time", "endtime"), edit_distance("endtime", "end_time"));
  EXPECT_EQ(edit_distance("end_time", "endtime"), 1u);
}

constexpr std::array<std::string_view, 6> body_keys{"name",    "material", "continuum",
                                                    "spacing", "density",  "velocity"};

TEST(NearestKey, SuggestsTheNearestCloseCandidate) {
  EXPECT_EQ(nearest_key("densty", body_keys), "density");
  EXPECT_EQ(nearest_key("Name", body_keys), "name");
  EXPECT_EQ(nearest_key("materail", body_keys), "material");
  EXPECT_EQ(nearest_key("velocty", body_keys), "velocity");
}

TEST(NearestKey, AcceptsAThirdOfTheLengthForLongKeys) {
  constexpr std::array<std::string_view, 2> run_keys{"smoothing_length_factor", "cfl"};
  // Distance 7, and 3 * 7 <= 23 letters of the longer key.
  EXPECT_EQ(edit_distance("smoothing_factor", "smoothing_length_factor"), 7u);
  EXPECT_EQ(nearest_key("smoothing_factor", run_keys), "smoothing_length_factor");
}

TEST(NearestKey, SuggestsNothingWhenNoCandidateIsClose) {
  EXPECT_EQ(nearest_key("colour", body_keys), std::nullopt);
  EXPECT_EQ(nearest_key("xyz", body_keys), std::nullopt);
  constexpr std::array<std::string_view, 1> short_key{"cd"};
  EXPECT_EQ(nearest_key("ab", short_key), std::nullopt);  // replacing every letter is no typo
  EXPECT_EQ(nearest_key("density", std::span<const std::string_view>{}), std::nullopt);
}

TEST(NearestKey, BreaksTiesByCandidateOrder) {
  constexpr std::array<std::string_view, 2> keys{"beta", "meta"};
  EXPECT_EQ(nearest_key("zeta", keys), "beta");
  constexpr std::array<std::string_view, 2> reversed{"meta", "beta"};
  EXPECT_EQ(nearest_key("zeta", reversed), "meta");
}

}  // namespace
}  // namespace shard
