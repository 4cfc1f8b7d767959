// Fragments (damage/fragments.hpp): a body cut into pieces gives exactly that many fragments,
// their masses add up to the total, each fragment's centroid and velocity are its particles', and
// bodies never share a fragment (docs/validation.md, case F3).

#include <gtest/gtest.h>

#include <numeric>

#include "shard/damage/fragments.hpp"
#include "shard/damage/pair_damage.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

PairDamageModel stress_model() {
  PairDamageModel model;
  model.strength = 1e9;
  return model;
}

TEST(Fragments, TwoCutsMakeFourFragmentsWhoseMassIsTheTotal) {
  Particles<2> p = testing::lattice_particles<2>(20, 1e-3, 1.3, 1000.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i] = Vec<2>(p.x[i][0] < 8e-3 ? -1.0 : 2.0, p.x[i][1] < 11e-3 ? 0.5 : -3.0);
    p.m[i] *= 1.0 + 0.01 * static_cast<double>(i % 7);  // unequal masses
  }
  PairDamage<2> damage({stress_model()});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  const auto kappa = Kernel<2>::support();
  EXPECT_EQ(find_fragments(p, damage.bonds(), damage.bond_damage(), kappa).fragments.size(), 1u);
  damage.break_bonds_crossing(Vec<2>(8e-3, 0.0), Vec<2>(1.0, 0.0));
  EXPECT_EQ(find_fragments(p, damage.bonds(), damage.bond_damage(), kappa).fragments.size(), 2u);
  damage.break_bonds_crossing(Vec<2>(0.0, 11e-3), Vec<2>(0.0, 1.0));
  const FragmentTable<2> table = find_fragments(p, damage.bonds(), damage.bond_damage(), kappa);
  ASSERT_EQ(table.fragments.size(), 4u);

  const double total = std::accumulate(p.m.begin(), p.m.end(), 0.0);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t f = 0; f < table.fragments.size(); ++f) {
    const Fragment<2>& fragment = table.fragments[f];
    sum += fragment.mass;
    count += fragment.particle_count;
    if (f > 0) {
      EXPECT_GE(table.fragments[f - 1].mass, fragment.mass);  // heaviest first
    }
    // Its particles: all in one quadrant, moving with the quadrant's velocity.
    double mass = 0.0;
    Vec<2> moment = Vec<2>::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (table.fragment_of[i] != static_cast<std::int32_t>(f)) continue;
      mass += p.m[i];
      moment += p.m[i] * p.x[i];
      EXPECT_NEAR((p.v[i] - fragment.velocity).norm(), 0.0, 1e-14);
    }
    EXPECT_NEAR(fragment.mass, mass, 1e-15 * total);
    EXPECT_NEAR((fragment.centroid - moment / mass).norm(), 0.0, 1e-15);
    EXPECT_GT(fragment.radius_of_gyration, 1e-3);
  }
  EXPECT_EQ(count, p.size());
  EXPECT_NEAR(sum, total, 1e-14 * total);  // round-off
  // The four quadrants: 8 x 11, 12 x 11, 8 x 9 and 12 x 9 particles, heaviest first.
  std::vector<std::size_t> sizes;
  for (const auto& f : table.fragments)
    sizes.push_back(f.particle_count);
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{72, 88, 108, 132}));
}

TEST(Fragments, BodiesAndSeparatedBondsDoNotJoinFragments) {
  Particles<2> p = testing::lattice_particles<2>(10, 1e-3, 1.3, 1000.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.body[i] = p.x[i][0] < 5e-3 ? 0 : 1;  // two bodies, one continuum
  PairDamage<2> damage({stress_model()});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  const auto kappa = Kernel<2>::support();
  FragmentTable<2> table = find_fragments(p, damage.bonds(), damage.bond_damage(), kappa);
  ASSERT_EQ(table.fragments.size(), 2u);
  EXPECT_NE(table.fragments[0].body, table.fragments[1].body);
  // Intact bonds stretched past the kernel support no longer join: pull the top row away.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i][1] > 9e-3) p.x[i][1] += 5e-3;
  table = find_fragments(p, damage.bonds(), damage.bond_damage(), kappa);
  EXPECT_EQ(table.fragments.size(), 4u);
}

}  // namespace
}  // namespace shard
