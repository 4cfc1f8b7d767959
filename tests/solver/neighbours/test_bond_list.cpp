// The reference bonds of total Lagrangian SPH (neighbours/bond_list.hpp) against brute force:
// every pair of one continuum within kappa h0_ij, the list full, grad0 W antisymmetric; with
// fewer rows than points (the mirror images of a symmetry plane are neighbours only) and after a
// reorder.

#include "shard/neighbours/bond_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <utility>

#include "support/lattice.hpp"

namespace shard {
namespace {

using BondSet = std::set<std::pair<std::size_t, std::size_t>>;

template <int Dim>
BondSet bond_set(const BondList<Dim>& bonds) {
  BondSet set;
  for (std::size_t i = 0; i < bonds.particle_count(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
      set.emplace(i, bonds.neighbours[k]);
  return set;
}

/// The bonds of the first `rows` points with every point, by brute force.
template <int Dim>
BondSet brute_force(const Particles<Dim>& p, std::size_t rows) {
  BondSet set;
  const double kappa = Kernel<Dim>::support();
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && p.continuum[i] == p.continuum[j] &&
          (p.x[i] - p.x[j]).norm() < kappa * 0.5 * (p.h[i] + p.h[j]))
        set.emplace(i, j);
  return set;
}

/// A jittered 2D lattice with h varying by +-30 % and two continua (the left and the right half).
Particles<2> mixed_particles() {
  Particles<2> p = testing::lattice_particles<2>(16, 0.01, 1.3);
  testing::jitter(p, 0.003, 0.3, 7);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.continuum[i] = p.x[i][0] < 0.08 ? 0 : 1;
  return p;
}

TEST(BondList, MatchesBruteForceWithVariableHAndContinua) {
  const Particles<2> p = mixed_particles();
  BondList<2> bonds;
  const Kernel<2> kernel(KernelType::cubic_spline);
  bonds.build(p.x, p.h, p.continuum, kernel);
  EXPECT_EQ(bonds.particle_count(), p.size());
  const BondSet found = bond_set(bonds);
  EXPECT_EQ(found, brute_force(p, p.size()));
  EXPECT_EQ(found.size(), bonds.bond_entries()) << "no duplicates";
  // Full, with grad0 W_ji = -grad0 W_ij exactly and its scalar symmetric; the gradient is
  // Kernel::gradient's to the last bit.
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k) {
      const std::size_t j = bonds.neighbours[k];
      const Vec<2> X_ij = p.x[i] - p.x[j];
      EXPECT_EQ(bonds.reference_gradient(k, X_ij),
                kernel.gradient(X_ij, X_ij.norm(), 0.5 * (p.h[i] + p.h[j])));
      const auto row = std::span(bonds.neighbours)
                           .subspan(bonds.offsets[j], bonds.offsets[j + 1] - bonds.offsets[j]);
      const auto at = std::find(row.begin(), row.end(), static_cast<std::uint32_t>(i));
      ASSERT_NE(at, row.end()) << i << " in " << j << "'s row";
      const std::size_t back = bonds.offsets[j] + static_cast<std::size_t>(at - row.begin());
      EXPECT_EQ(bonds.dW0_scale[back], bonds.dW0_scale[k]);
      EXPECT_EQ(bonds.reference_gradient(back, p.x[j] - p.x[i]),
                (-bonds.reference_gradient(k, X_ij)).eval());
    }
}

TEST(BondList, GivesRowsToTheFirstPointsOnlyAndKeepsTheOthersThroughAReorder) {
  const Particles<2> p = mixed_particles();
  const std::size_t rows = p.size() / 2;
  BondList<2> bonds;
  const Kernel<2> kernel(KernelType::cubic_spline);
  bonds.build(p.x, p.h, p.continuum, kernel, rows);
  EXPECT_EQ(bonds.particle_count(), rows);
  const BondSet found = bond_set(bonds);
  EXPECT_EQ(found, brute_force(p, rows));
  std::size_t beyond = 0;
  for (const auto& [i, j] : found)
    beyond += j >= rows ? 1 : 0;
  EXPECT_GT(beyond, 0u) << "the points without rows must be neighbours";

  // Reverse the first `rows` points: their rows and indices are renumbered, the others' indices
  // stay, and each row keeps its bonds' values in order.
  std::vector<std::size_t> new_to_old(rows);
  std::iota(new_to_old.rbegin(), new_to_old.rend(), std::size_t{0});
  const BondList<2> before = bonds;
  // A per-bond array of the caller's moves with the bonds: here each entry's old index.
  std::vector<double> entry(bonds.bond_entries());
  std::iota(entry.begin(), entry.end(), 0.0);
  std::vector<double>* with_bonds[] = {&entry};
  bonds.permute(new_to_old, with_bonds);
  ASSERT_EQ(bonds.particle_count(), rows);
  for (std::size_t k = 0; k < rows; ++k) {
    const std::size_t old = new_to_old[k];
    ASSERT_EQ(bonds.offsets[k + 1] - bonds.offsets[k],
              before.offsets[old + 1] - before.offsets[old]);
    for (std::size_t e = 0; e < bonds.offsets[k + 1] - bonds.offsets[k]; ++e) {
      const std::size_t j_old = before.neighbours[before.offsets[old] + e];
      const std::size_t j_new = bonds.neighbours[bonds.offsets[k] + e];
      EXPECT_EQ(j_new, j_old < rows ? rows - 1 - j_old : j_old);
      EXPECT_EQ(bonds.dW0_scale[bonds.offsets[k] + e], before.dW0_scale[before.offsets[old] + e]);
      EXPECT_EQ(entry[bonds.offsets[k] + e], static_cast<double>(before.offsets[old] + e));
    }
  }
}

}  // namespace
}  // namespace shard
