// The pair-damage package (damage/pair_damage.hpp): bonds evolve symmetrically, the interaction
// pairs lose broken bonds and the pairs across a crack, a reorder keeps every bond's damage, the
// bond list is total-lagrangian's, and a run with damaging bonds conserves momentum and energy
// with each formulation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "shard/damage/pair_damage.hpp"
#include "shard/formulations/total_lagrangian.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/neighbours/neighbour_search.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

PairDamageModel stress_model(double strength) {
  PairDamageModel model;
  model.strength = strength;
  return model;
}

/// A jittered 2D lattice with a random stress state: S symmetric trace-free, p of either sign.
Particles<2> stressed_particles(unsigned seed) {
  Particles<2> p = testing::lattice_particles<2>(12, 1e-3, 1.3, 1000.0);
  testing::jitter(p, 1e-4, 0.1, seed);
  std::mt19937_64 random(seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = u(random), b = u(random);
    p.S[i] << a, b, b, -a;
    p.S[i] *= 1e8;
    p.p[i] = 1e8 * u(random);
  }
  return p;
}

/// D of every bond by (id_i, id_j).
std::map<std::pair<std::int64_t, std::int64_t>, double> damage_by_ids(const PairDamage<2>& d,
                                                                      const Particles<2>& p) {
  std::map<std::pair<std::int64_t, std::int64_t>, double> out;
  const auto& bonds = d.bonds();
  const auto D = d.bond_damage();
  for (std::size_t i = 0; i < bonds.particle_count(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
      out[{p.id[i], p.id[bonds.neighbours[k]]}] = D[k];
  return out;
}

TEST(PairDamage, BothEntriesOfABondEvolveAlike) {
  Particles<2> p = stressed_particles(7);
  PairDamage<2> damage({stress_model(0.5e8)});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  // Move the particles so that the stretch differs from zero, then advance once.
  testing::jitter(p, 5e-5, 0.0, 9);
  damage.advance(p, 1e-6, 1e-8);
  const auto D = damage_by_ids(damage, p);
  std::size_t broken = 0;
  for (const auto& [ids, value] : D) {
    ASSERT_EQ(value, D.at({ids.second, ids.first})) << ids.first << " " << ids.second;
    broken += value == 1.0 ? 1 : 0;
  }
  EXPECT_GT(broken, 0u);
  EXPECT_LT(broken, D.size());  // the threshold splits the random pairs
  EXPECT_EQ(damage.broken_bond_count() * 2, broken);
}

TEST(PairDamage, WithoutBrokenBondsThePairsAreTheSearchsWithWeightOne) {
  Particles<2> p = stressed_particles(3);
  NeighbourSearch<2> search;
  search.rebuild(p);
  PairDamage<2> damage({stress_model(1e12)});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  damage.advance(p, 1e-6, 1e-8);
  const PairList& pairs = damage.interaction_pairs(search.pairs(), p);
  EXPECT_EQ(pairs.offsets, search.pairs().offsets);
  EXPECT_EQ(pairs.neighbours, search.pairs().neighbours);
  for (const double w : damage.pair_weights())
    ASSERT_EQ(w, 1.0);
}

TEST(PairDamage, KeepsUnbreakableBondsForTheFragmentsOfParticleDamage) {
  // No material with pair damage, bonds kept (Grady-Kipp): active, nothing breaks, every pair
  // interacts with weight 1, and a cut breaks nothing.
  Particles<2> p = stressed_particles(5);
  NeighbourSearch<2> search;
  search.rebuild(p);
  PairDamage<2> damage({std::nullopt}, true);
  EXPECT_TRUE(damage.active());
  EXPECT_FALSE(damage.breaks_bonds());
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  EXPECT_GT(damage.bonds().bond_entries(), 0u);
  testing::jitter(p, 5e-5, 0.0, 9);
  damage.advance(p, 1e-6, 1e-8);
  EXPECT_EQ(damage.break_bonds_crossing(Vec<2>(6e-3, 0.0), Vec<2>(1.0, 0.0)), 0u);
  EXPECT_EQ(damage.broken_bond_count(), 0u);
  const PairList& pairs = damage.interaction_pairs(search.pairs(), p);
  EXPECT_EQ(pairs.neighbours, search.pairs().neighbours);
  for (const double w : damage.pair_weights())
    ASSERT_EQ(w, 1.0);
  EXPECT_FALSE(PairDamage<2>({std::nullopt}).active());
}

TEST(PairDamage, ACutLeavesNoPairAcrossItAndAReorderKeepsEveryBond) {
  Particles<2> p = testing::lattice_particles<2>(12, 1e-3, 1.3, 1000.0);
  const double cut = 6e-3;
  NeighbourSearch<2> search;
  search.rebuild(p);
  PairDamage<2> damage({stress_model(1e9)});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  const std::size_t broken = damage.break_bonds_crossing(Vec<2>(cut, 0.0), Vec<2>(1.0, 0.0));
  EXPECT_GT(broken, 0u);
  EXPECT_EQ(damage.broken_bond_count(), broken);
  const auto pair_ids = [&](const PairList& pairs) {
    std::set<std::pair<std::int64_t, std::int64_t>> ids;
    for (std::size_t i = 0; i < pairs.particle_count(); ++i)
      for (const std::uint32_t j : pairs.of(i))
        ids.insert({p.id[i], p.id[j]});
    return ids;
  };
  const PairList& pairs = damage.interaction_pairs(search.pairs(), p);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const std::uint32_t j : pairs.of(i)) {
      const bool crosses = (p.x[i][0] < cut) != (p.x[j][0] < cut);
      const double r = (p.x[i] - p.x[j]).norm();
      ASSERT_FALSE(crosses && r < 2.0 * p.h[i]) << p.id[i] << " " << p.id[j];
      ++kept;
    }
  }
  EXPECT_LT(kept, search.pairs().pair_entries());
  const auto before_ids = pair_ids(pairs);
  const auto before_damage = damage_by_ids(damage, p);

  // A random reorder of the particles, the package and the search alike.
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(5));
  p.permute(order);
  damage.on_reorder(order);
  search.rebuild(p);
  EXPECT_EQ(damage_by_ids(damage, p), before_damage);
  EXPECT_EQ(pair_ids(damage.interaction_pairs(search.pairs(), p)), before_ids);
  EXPECT_EQ(damage.broken_bond_count(), broken);
}

// A finite crack (half-length 3 mm about y = 6 mm on the plane x = 6.25 mm) breaks exactly the
// bonds that cross the plane within 3 mm of its centre, and fewer than the whole plane does.
TEST(PairDamage, AFiniteCrackBreaksOnlyTheBondsCrossingWithinItsExtent) {
  Particles<2> p = testing::lattice_particles<2>(12, 1e-3, 1.3, 1000.0);
  const Vec<2> centre(6.25e-3, 6e-3), normal(1.0, 0.0);
  const double extent = 3e-3;
  PairDamage<2> whole({stress_model(1e9)}), finite({stress_model(1e9)});
  whole.initialise(p, Kernel<2>(KernelType::cubic_spline));
  finite.initialise(p, Kernel<2>(KernelType::cubic_spline));
  const std::size_t all = whole.break_bonds_crossing(centre, normal);
  const std::size_t some = finite.break_bonds_crossing(centre, normal, extent);
  EXPECT_GT(some, 0u);
  EXPECT_LT(some, all);
  const auto& bonds = finite.bonds();
  const auto D = finite.bond_damage();
  std::size_t counted = 0;
  for (std::size_t i = 0; i < bonds.particle_count(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k) {
      const Vec<2>& a = p.x[i];
      const Vec<2>& b = p.x[bonds.neighbours[k]];
      const double da = a[0] - centre[0], db = b[0] - centre[0];
      bool crosses = (da >= 0.0) != (db >= 0.0);
      if (crosses) {
        const Vec<2> at = a + da / (da - db) * (b - a);
        crosses = (at - centre).norm() <= extent;
      }
      EXPECT_EQ(D[k], crosses ? 1.0 : 0.0) << p.id[i] << " " << p.id[bonds.neighbours[k]];
      counted += crosses ? 1 : 0;
    }
  EXPECT_EQ(counted, 2 * some);
}

TEST(PairDamage, ACutClosedInCompressionCarriesItAgain) {
  Particles<2> p = testing::lattice_particles<2>(12, 1e-3, 1.3, 1000.0);
  NeighbourSearch<2> search;
  search.rebuild(p);
  PairDamage<2> damage({stress_model(1e9)});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  damage.break_bonds_crossing(Vec<2>(6e-3, 0.0), Vec<2>(1.0, 0.0));
  const std::size_t open = damage.interaction_pairs(search.pairs(), p).pair_entries();
  for (double& pressure : p.p)
    pressure = 1e8;  // everything in compression: the cut is closed
  const PairList& closed = damage.interaction_pairs(search.pairs(), p);
  EXPECT_EQ(closed.neighbours, search.pairs().neighbours);
  EXPECT_GT(closed.pair_entries(), open);
  for (const double w : damage.pair_weights())
    ASSERT_EQ(w, 1.0);
}

TEST(PairDamage, ByContactASeparatedPairLeavesTheSphSumsForTheCrackContact) {
  Particles<2> p = testing::lattice_particles<2>(12, 1e-3, 1.3, 1000.0);
  NeighbourSearch<2> search;
  search.rebuild(p);
  PairDamageModel model = stress_model(1e9);
  model.closure = CrackClosure::contact;
  PairDamage<2> damage({model});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  damage.break_bonds_crossing(Vec<2>(6e-3, 0.0), Vec<2>(1.0, 0.0));
  for (double& pressure : p.p)
    pressure = 1e8;  // in compression: still no SPH interaction across the cut
  const PairList& pairs = damage.interaction_pairs(search.pairs(), p);
  const PairList& separated = damage.separated_pairs();
  ASSERT_EQ(separated.particle_count(), p.size());
  EXPECT_EQ(pairs.pair_entries() + separated.pair_entries(), search.pairs().pair_entries());
  EXPECT_GT(separated.pair_entries(), 0u);
  // Every pair across the cut is separated (beside it, the pairs of the cut's particles that
  // were not bonded at the start are too).
  std::set<std::pair<std::size_t, std::size_t>> listed;
  std::size_t across = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const std::uint32_t j : pairs.of(i))
      ASSERT_EQ(p.x[i][0] < 6e-3, p.x[j][0] < 6e-3) << "an SPH pair across the cut";
    for (const std::uint32_t j : separated.of(i)) {
      across += (p.x[i][0] < 6e-3) != (p.x[j][0] < 6e-3);
      listed.insert({i, j});
    }
  }
  EXPECT_GT(across, 0u);
  for (const auto& [i, j] : listed)
    ASSERT_TRUE(listed.count({j, i})) << "both entries of every separated pair";
}

TEST(PairDamage, ItsBondsAreThoseOfTotalLagrangian) {
  Particles<2> p = stressed_particles(11);
  PairDamage<2> damage({stress_model(1e9)});
  damage.initialise(p, Kernel<2>(KernelType::cubic_spline));
  TotalLagrangianSph<2> tl(FormulationSettings{});
  NeighbourSearch<2> search;
  search.rebuild(p);
  tl.update_density(p, search.pairs());
  EXPECT_EQ(tl.bonds().offsets, damage.bonds().offsets);
  EXPECT_EQ(tl.bonds().neighbours, damage.bonds().neighbours);
}

/// A 2D elastic plate stretched apart (v_x = +-V on the two halves) with strain-softening bonds:
/// the bonds at the middle damage partly and then break; momentum is exact and the energy
/// (kinetic + internal) is conserved to the time integration's error.
/// A 24 mm square elastic aluminium plate (1 mm spacing) whose bonds damage by `law`, its two
/// halves moving at v_x = -V (x < 12 mm) and +V: apart for V > 0, together for V < 0.
Model<2> aluminium_plate_in_halves(const PairDamageModel& law, double V) {
  Model<2> model;
  model.particles = testing::lattice_particles<2>(24, 1e-3, 1.3, 2700.0);
  auto& p = model.particles;
  MaterialPreset preset = find_material_preset("al-6061-t6");
  preset.strength = StrengthChoice(elastic_strength_model());
  preset.strength.set("shear_modulus", 26e9);
  Material material = make_material(preset, "aluminium");
  material.pair_damage = law;
  model.materials = {material};
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = preset.density;
    p.m[i] = preset.density * 1e-6;
    p.v[i][0] = p.x[i][0] < 12e-3 ? -V : V;
    p.T[i] = 298.0;
  }
  return model;
}

void check_conservation_while_bonds_break(const std::string& formulation,
                                          CrackClosure closure = CrackClosure::sph) {
  PairDamageModel law;
  law.criterion = PairDamageCriterion::strain;
  law.strain = 0.002;
  law.evolution = PairDamageEvolution::linear_strain;
  law.softening_strain = 0.004;
  law.closure = closure;
  Model<2> model = aluminium_plate_in_halves(law, 40.0);
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  model.end_time = 4e-6;
  Simulation<2> simulation(std::move(model));
  const Diagnostics start = simulation.diagnostics();
  double partial = 0.0;
  while (!simulation.finished()) {
    simulation.step();
    const auto D = simulation.package<PairDamage<2>>().bond_damage();
    partial = std::max<double>(
        partial, static_cast<double>(std::count_if(D.begin(), D.end(),
                                                   [](double d) { return d > 0.0 && d < 1.0; })));
  }
  const Diagnostics end = simulation.diagnostics();
  const double scale = start.kinetic_energy;
  const double energy_error = std::abs(end.total_energy() - start.total_energy()) / scale;
  const double momentum_error =
      std::hypot(end.momentum[0], end.momentum[1], end.momentum[2]) / end.momentum_scale;
  std::printf(
      "%s: %zu bonds broken, up to %.0f partly damaged entries, energy error %.2e, "
      "momentum error %.2e\n",
      formulation.c_str(), simulation.package<PairDamage<2>>().broken_bond_count(), partial,
      energy_error, momentum_error);
  EXPECT_GT(simulation.package<PairDamage<2>>().broken_bond_count(), 10u) << formulation;
  EXPECT_GT(partial, 0.0) << formulation;
  EXPECT_LT(momentum_error, 1e-12) << formulation;
  EXPECT_LT(energy_error, 5e-3) << formulation;
}

TEST(PairDamage, StandardConservesWhileBondsBreak) {
  check_conservation_while_bonds_break("standard");
}
TEST(PairDamage, CnsphConservesWhileBondsBreak) {
  check_conservation_while_bonds_break("cnsph");
}
TEST(PairDamage, TotalLagrangianConservesWhileBondsBreak) {
  check_conservation_while_bonds_break("total-lagrangian");
}
TEST(PairDamage, StandardConservesWhileBondsBreakWithCrackClosureByContact) {
  check_conservation_while_bonds_break("standard", CrackClosure::contact);
}

/// The two halves of a pre-cut elastic plate driven into each other at +-V (closure by contact):
/// the crack contact stops and returns them (no particle crosses the cut), momentum is exact and
/// kinetic + internal + contact energy is conserved to the time integration's error.
TEST(PairDamage, ACutPressedShutByContactPushesTheHalvesApartAgain) {
  PairDamageModel law = stress_model(1e12);  // nothing breaks but the cut
  law.closure = CrackClosure::contact;
  constexpr double V = 20.0, cut = 12e-3;
  Model<2> model = aluminium_plate_in_halves(law, -V);
  const auto& p = model.particles;
  model.initial_cracks.push_back({Vec<2>(cut, 0.0), Vec<2>(1.0, 0.0)});
  model.end_time = 6e-6;  // beyond the 2 L / c = 4 us of the halves' rebound
  // The side of the cut of each particle (by id), and the two columns that face each other.
  std::vector<int> side(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i][0];
    side[static_cast<std::size_t>(p.id[i])] =
        x < cut - 1e-3 ? -2 : (x < cut ? -1 : (x < cut + 1e-3 ? 1 : 2));
  }
  Simulation<2> simulation(std::move(model));
  const Diagnostics start = simulation.diagnostics();
  double closest = 1.0, peak_contact = 0.0;
  while (!simulation.finished()) {
    simulation.step();
    const auto& q = simulation.particles();
    double left = 0.0, right = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const int s = side[static_cast<std::size_t>(q.id[i])];
      if (s == -1) left += q.x[i][0] / 24.0;  // the mean x of the column left of the cut
      if (s == 1) right += q.x[i][0] / 24.0;
    }
    closest = std::min(closest, right - left);
    peak_contact = std::max(peak_contact, simulation.diagnostics().potential_energy);
  }
  const Diagnostics end = simulation.diagnostics();
  const double energy_error =
      std::abs(end.total_energy() - start.total_energy()) / start.kinetic_energy;
  double left_velocity = 0.0;
  const auto& q = simulation.particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (side[static_cast<std::size_t>(q.id[i])] < 0) left_velocity += q.v[i][0] / (q.size() / 2.0);
  std::printf(
      "closest approach %.3f mm, peak contact energy %.3e J/m, left half at %.2f m/s, "
      "energy error %.2e\n",
      closest * 1e3, peak_contact, left_velocity, energy_error);
  EXPECT_GT(closest, 0.5e-3);
  EXPECT_GT(peak_contact, 0.0);
  EXPECT_LT(left_velocity, 0.0);  // returned: moving back to the left
  const double momentum_error =
      std::hypot(end.momentum[0], end.momentum[1], end.momentum[2]) / end.momentum_scale;
  EXPECT_LT(momentum_error, 1e-12);
  EXPECT_LT(energy_error, 5e-3);
}

}  // namespace
}  // namespace shard
