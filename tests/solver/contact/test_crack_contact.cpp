// Crack closure by contact (contact/crack_contact.hpp): the shifted penalty force vanishes at the
// spacing and beyond, pushes a pair pressed closer apart, is minus the derivative of the pair's
// energy (checked by finite differences) and equal and opposite on the two particles.

#include <gtest/gtest.h>

#include <cmath>

#include "shard/contact/crack_contact.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/neighbours/pair_list.hpp"

namespace shard {
namespace {

constexpr double kSpacing = 1e-3;

std::vector<Material> steel_closing_by_contact() {
  Material steel = make_material(find_material_preset("4340-steel"), "steel");
  PairDamageModel model;
  model.strength = 1e9;
  model.closure = CrackClosure::contact;
  steel.pair_damage = model;
  return {steel};
}

/// Two steel particles at distance r along x, listed as a separated pair (both entries).
Particles<2> pair_at(double r) {
  Particles<2> p;
  p.resize(2);
  for (std::size_t i = 0; i < 2; ++i) {
    p.rho[i] = 7850.0;
    p.m[i] = 7850.0 * kSpacing * kSpacing;
    p.h[i] = 1.3 * kSpacing;
    p.c[i] = 5900.0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  p.x[1][0] = r;
  return p;
}

PairList both_entries() {
  PairList pairs;
  pairs.offsets = {0, 1, 2};
  pairs.neighbours = {1, 0};
  return pairs;
}

TEST(CrackContact, NoForceFromTheSpacingOnARepulsionCloserAndTheForceIsMinusTheEnergysSlope) {
  const std::vector<Material> materials = steel_closing_by_contact();
  const CrackContact<2> contact(materials, pair_at(kSpacing), KernelType::cubic_spline);
  ASSERT_TRUE(contact.active());
  EXPECT_DOUBLE_EQ(contact.smoothing_length(0), 1.3 * kSpacing);
  const auto force_and_energy = [&](double r) {
    Particles<2> p = pair_at(r);
    CrackContact<2> c = contact;
    c.add_rates(p, both_entries());
    EXPECT_EQ(p.a[0][0] * p.m[0], -p.a[1][0] * p.m[1]) << "r = " << r;  // equal and opposite
    EXPECT_EQ(p.a[0][1], 0.0);
    return std::make_pair(p.a[1][0] * p.m[1], c.energy());  // the force on the particle at +r
  };
  for (const double r : {1.0, 1.2, 2.5}) {
    const auto [force, energy] = force_and_energy(r * kSpacing);
    EXPECT_EQ(force, 0.0) << r;
    EXPECT_EQ(energy, 0.0) << r;
  }
  for (const double r : {0.5, 0.7, 0.9, 0.99}) {
    const double x = r * kSpacing, step = 1e-7 * kSpacing;
    const auto [force, energy] = force_and_energy(x);
    EXPECT_GT(force, 0.0) << r;  // pushes the particle at +r away
    EXPECT_GT(energy, 0.0) << r;
    const double slope =
        (force_and_energy(x + step).second - force_and_energy(x - step).second) / (2.0 * step);
    EXPECT_NEAR(force, -slope, 1e-5 * std::abs(force)) << r;
  }
  // The stiffness rule: pressed closer by a strain eps the pair resists with about M eps over
  // the face dp (M = rho c^2): the force rises steadily from zero at the spacing.
  const double near = force_and_energy(0.999 * kSpacing).first;
  const double M = 7850.0 * 5900.0 * 5900.0;
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, 10.0 * M * 1e-3 * kSpacing);
}

TEST(CrackContact, ANonPositiveModulusIsRefused) {
  const std::vector<Material> materials = steel_closing_by_contact();
  Particles<2> p = pair_at(kSpacing);
  p.c[0] = p.c[1] = 0.0;
  EXPECT_THROW(CrackContact<2>(materials, p, KernelType::cubic_spline), std::invalid_argument);
  std::vector<Material> by_sph = materials;
  by_sph[0].pair_damage->closure = CrackClosure::sph;
  EXPECT_FALSE(CrackContact<2>(by_sph, p, KernelType::cubic_spline).active());
}

}  // namespace
}  // namespace shard
