// Cell-list pair search against brute force (docs/validation.md, case A5) and the skin rule.

#include "shard/neighbours/neighbour_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "support/lattice.hpp"

namespace shard {
namespace {

std::set<std::pair<std::size_t, std::size_t>> pair_set(const PairList& pairs) {
  std::set<std::pair<std::size_t, std::size_t>> set;
  for (std::size_t i = 0; i < pairs.particle_count(); ++i)
    for (const auto j : pairs.of(i))
      set.emplace(i, j);
  return set;
}

template <int Dim>
void expect_same_pairs_as_brute_force(Particles<Dim> p) {
  NeighbourSearch<Dim> search({2.0, 0.1});
  search.rebuild(p);
  const auto expected = brute_force_pairs(p, 2.0, search.skin());
  const auto found = pair_set(search.pairs());
  EXPECT_EQ(found, pair_set(expected)) << Dim << "D, " << p.size() << " particles";
  EXPECT_EQ(search.pairs().pair_entries(), expected.pair_entries()) << "duplicates in the list";
  // The list is full: (i, j) listed iff (j, i) listed.
  for (const auto& [i, j] : found)
    EXPECT_TRUE(found.count({j, i}));
}

TEST(NeighbourSearch, LatticeMatchesBruteForce) {
  expect_same_pairs_as_brute_force(testing::lattice_particles<1>(200, 0.01, 1.3));
  expect_same_pairs_as_brute_force(testing::lattice_particles<2>(30, 0.01, 1.3));
  expect_same_pairs_as_brute_force(testing::lattice_particles<3>(10, 0.01, 1.3));
}

TEST(NeighbourSearch, RandomPositionsAndVariableHMatchBruteForce) {
  auto p1 = testing::lattice_particles<1>(300, 0.01, 1.3);
  testing::jitter(p1, 0.004, 0.5, 1);
  expect_same_pairs_as_brute_force(p1);
  auto p2 = testing::lattice_particles<2>(30, 0.01, 1.3);
  testing::jitter(p2, 0.004, 0.5, 2);
  expect_same_pairs_as_brute_force(p2);
  auto p3 = testing::lattice_particles<3>(12, 0.01, 1.3);
  testing::jitter(p3, 0.004, 0.5, 3);
  expect_same_pairs_as_brute_force(p3);
}

TEST(NeighbourSearch, ParticlesOfDifferentContinuaAreNotPaired) {
  auto p = testing::lattice_particles<2>(20, 0.01, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.continuum[i] = p.x[i][0] < 0.1 ? 0 : 1;
  NeighbourSearch<2> search;
  search.rebuild(p);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const auto j : search.pairs().of(i)) {
      EXPECT_EQ(p.continuum[i], p.continuum[j]);
      ++pairs;
    }
  EXPECT_GT(pairs, 0u);
  expect_same_pairs_as_brute_force(p);
}

TEST(NeighbourSearch, SparseCloudDoesNotExplodeTheGrid) {
  // Two clusters far apart: the cell edge grows instead of allocating ~1e12 cells.
  auto p = testing::lattice_particles<3>(6, 0.01, 1.3);
  for (std::size_t i = 0; i < p.size() / 2; ++i)
    p.x[i] += Vec<3>::Constant(1000.0);
  NeighbourSearch<3> search;
  search.rebuild(p);
  EXPECT_LE(search.cells().cell_count(), 4 * p.size() + 1);
  expect_same_pairs_as_brute_force(p);
}

TEST(NeighbourSearch, RebuildsOnlyWhenTheSkinIsUsedUp) {
  auto p = testing::lattice_particles<2>(20, 0.01, 1.3);
  NeighbourSearch<2> search({2.0, 0.1});
  EXPECT_TRUE(search.update(p));
  const double skin = search.skin();
  // Moving one particle by less than skin / 2 keeps the list.
  p.x[5][0] += 0.45 * skin;
  EXPECT_FALSE(search.update(p));
  // Past skin / 2 the list is rebuilt, and is again complete.
  p.x[5][0] += 0.1 * skin;
  EXPECT_TRUE(search.update(p));
  EXPECT_EQ(pair_set(search.pairs()), pair_set(brute_force_pairs(p, 2.0, search.skin())));
  // Growth of h counts too: kappa * dh > skin.
  p.h[7] += 0.6 * skin;
  EXPECT_TRUE(search.update(p));
}

TEST(NeighbourSearch, ARowLimitLeavesTheLaterRowsEmptyAndTheOthersWhole) {
  auto p = testing::lattice_particles<2>(20, 0.01, 1.3);
  testing::jitter(p, 0.002, 0.1, 3);
  NeighbourSearch<2> search({2.0, 0.1});
  search.set_row_limit(150);
  search.rebuild(p);
  const auto full = brute_force_pairs(p, 2.0, search.skin());
  std::set<std::pair<std::size_t, std::size_t>> expected;
  for (const auto& [i, j] : pair_set(full))
    if (i < 150) expected.emplace(i, j);
  EXPECT_EQ(pair_set(search.pairs()), expected);
  ASSERT_EQ(search.pairs().particle_count(), p.size());
  for (std::size_t i = 150; i < p.size(); ++i)
    EXPECT_TRUE(search.pairs().of(i).empty()) << i;
}

TEST(NeighbourSearch, ListStaysValidWhileWithinTheSkin) {
  // Every pair inside the support after moves below the skin bound is in the old list.
  auto p = testing::lattice_particles<3>(10, 0.01, 1.3);
  testing::jitter(p, 0.003, 0.2, 7);
  NeighbourSearch<3> search({2.0, 0.2});
  search.rebuild(p);
  const auto listed = pair_set(search.pairs());
  auto moved = p;
  testing::jitter(moved, 0.2 * search.skin() / std::sqrt(3.0), 0.0, 8);
  ASSERT_FALSE(search.update(moved));
  for (const auto& pair : pair_set(brute_force_pairs(moved, 2.0, 0.0)))
    EXPECT_TRUE(listed.count(pair));
}

}  // namespace
}  // namespace shard

namespace shard {
namespace {

// Contact pairs (different continua, bodies in contact, r < reach + skin) from the same cell pass
// as the SPH pairs, against brute force: a 2D and a 3D lattice split into three bodies of three
// continua, of which only bodies 0-1 and 1-2 are in contact, with different reaches (one larger
// than the SPH reach, so the cell size follows it).
template <int Dim>
void expect_contact_pairs_as_brute_force(std::size_t per_side) {
  Particles<Dim> p = testing::lattice_particles<Dim>(per_side, 0.01, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int body =
        p.x[i][0] < 0.3 * per_side * 0.01 ? 0 : (p.x[i][0] < 0.6 * per_side * 0.01 ? 1 : 2);
    p.body[i] = p.continuum[i] = body;
  }
  std::vector<double> reach(9, 0.0);
  reach[0 * 3 + 1] = reach[1 * 3 + 0] = 0.026;
  reach[1 * 3 + 2] = reach[2 * 3 + 1] = 0.04;  // above kappa h = 0.026
  NeighbourSearch<Dim> search({2.0, 0.1});
  search.set_contact_reach(reach, 3);
  search.rebuild(p);
  const auto expected = brute_force_contact_pairs(p, reach, 3, search.skin());
  const auto found = pair_set(search.contact_pairs());
  EXPECT_FALSE(found.empty());
  EXPECT_EQ(found, pair_set(expected)) << Dim << "D";
  for (const auto& [i, j] : found) {
    EXPECT_NE(p.body[i], p.body[j]);
    EXPECT_FALSE((p.body[i] == 0 && p.body[j] == 2) || (p.body[i] == 2 && p.body[j] == 0))
        << "bodies 0 and 2 are not in contact";
  }
  // The SPH pairs stay within each continuum, as without contact.
  EXPECT_EQ(pair_set(search.pairs()), pair_set(brute_force_pairs(p, 2.0, search.skin())));
}

TEST(NeighbourSearch, ContactPairsMatchBruteForce) {
  expect_contact_pairs_as_brute_force<2>(30);
  expect_contact_pairs_as_brute_force<3>(10);
}

// A search that does not list the SPH pairs keeps everything else of a listing one: the same
// contact pairs, cells, skin and rebuilds, and listed_count() gives the rows it would have had,
// at the positions of the last build (the particles have moved since).
TEST(NeighbourSearch, WithoutListingKeepsTheContactsAndCountsTheRows) {
  Particles<2> p = testing::lattice_particles<2>(30, 0.01, 1.3);
  testing::jitter(p, 0.002, 0.3, 5);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.body[i] = p.continuum[i] = p.x[i][0] < 0.15 ? 0 : 1;
  const std::vector<double> reach = {0.0, 0.03, 0.03, 0.0};
  NeighbourSearch<2> listing({2.0, 0.1}), counting({2.0, 0.1});
  listing.set_contact_reach(reach, 2);
  counting.set_contact_reach(reach, 2);
  counting.set_list_pairs(false);
  EXPECT_TRUE(listing.lists_pairs());
  EXPECT_FALSE(counting.lists_pairs());
  for (int move = 0; move < 3; ++move) {
    listing.update(p);
    counting.update(p);
    ASSERT_EQ(counting.rebuild_count(), listing.rebuild_count());
    EXPECT_EQ(counting.skin(), listing.skin());
    EXPECT_EQ(counting.pairs().pair_entries(), 0u);
    EXPECT_EQ(counting.pairs().particle_count(), p.size()) << "empty rows, not none";
    EXPECT_EQ(counting.contact_pairs().offsets, listing.contact_pairs().offsets);
    EXPECT_EQ(counting.contact_pairs().neighbours, listing.contact_pairs().neighbours);
    std::size_t listed = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t row = listing.pairs().offsets[i + 1] - listing.pairs().offsets[i];
      EXPECT_EQ(counting.listed_count(p.continuum, i), row) << "particle " << i;
      EXPECT_EQ(listing.listed_count(p.continuum, i), row) << "particle " << i;
      listed += row;
    }
    EXPECT_GT(listed, 0u);
    for (auto& x : p.x)
      x[0] += 0.0015;  // beyond half the skin (0.0026 / 2) over two moves: a rebuild
    p.x[0][1] += 0.004;
  }
  EXPECT_GE(listing.rebuild_count(), 2);
  EXPECT_EQ(counting.listed_count(p.continuum, p.size()), 0u) << "beyond the rows";
}

TEST(NeighbourSearch, NoContactReachMeansNoContactList) {
  Particles<2> p = testing::lattice_particles<2>(10, 0.01, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.body[i] = p.continuum[i] = static_cast<int>(i % 2);
  NeighbourSearch<2> search({2.0, 0.1});
  search.set_contact_reach(std::vector<double>(4, 0.0), 2);
  search.rebuild(p);
  EXPECT_EQ(search.contact_pairs().pair_entries(), 0u);
  EXPECT_THROW(search.set_contact_reach(std::vector<double>(3, 0.0), 2), std::invalid_argument);
}

}  // namespace
}  // namespace shard
