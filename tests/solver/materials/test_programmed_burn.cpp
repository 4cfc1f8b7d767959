// The programmed burn (materials/programmed_burn.hpp): lighting times and burn fractions (the
// lighting-time ramp F1 and the compression burn F2) against values computed by hand, the earliest
// of two detonation points, the bodies a detonation lights, a burn fraction that never decreases,
// the pressure F p_JWL with the products' sound speed, and the refusals.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "shard/materials/ideal_gas.hpp"
#include "shard/materials/jwl_eos.hpp"
#include "shard/materials/material.hpp"
#include "shard/materials/programmed_burn.hpp"

namespace shard {
namespace {

// Comp B as case F5 of docs/validation.md lists it (Uintah JWLEOSCompBProd), E0 = 8.5 GJ/m^3
// (Dobratz & Crawford).
JwlParameters comp_b() {
  return {1717.0, 502.95e9, 3.996e9, 4.062, 0.948, 0.35, 8.5e9};
}

/// Material 0: Comp B products; material 1: an inert ideal gas.
std::vector<Material> explosive_and_gas() {
  std::vector<Material> materials;
  materials.push_back({"comp-b", std::make_shared<JwlEos>(comp_b())});
  materials.back().reference_density = 1717.0;
  materials.push_back({"air", std::make_shared<IdealGas>(IdealGasParameters{1.4})});
  return materials;
}

/// n particles at the given positions, all of body 0 and material 0, h = 1 mm.
Particles<2> particles_at(const std::vector<Vec<2>>& x) {
  Particles<2> p;
  p.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.x[i] = x[i];
    p.rho[i] = 1717.0;
    p.e[i] = 8.5e9 / 1717.0;
    p.h[i] = 1e-3;
    p.m[i] = 1717.0 * 1e-6;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

TEST(ProgrammedBurn, LightingTimeAndRampByHand) {
  // |(0.03, 0.04) - (0, 0)| = 0.05 m at 8000 m/s: 6.25 us after t_det = 1 us.
  EXPECT_DOUBLE_EQ(lighting_time<2>(Vec<2>(0.03, 0.04), Vec<2>(0.0, 0.0), 1e-6, 8000.0), 7.25e-6);
  // 1D and 3D: 2 mm at 5000 m/s is 0.4 us; sqrt(1 + 4 + 4) = 3 mm at 6000 m/s is 0.5 us.
  EXPECT_DOUBLE_EQ(lighting_time<1>(Vec<1>(-1e-3), Vec<1>(1e-3), 0.0, 5000.0), 4e-7);
  EXPECT_NEAR(lighting_time<3>(Vec<3>(1e-3, 2e-3, 2e-3), Vec<3>::Zero(), 0.0, 6000.0), 5e-7, 1e-20);
  // Burn time w h / D = 1.5 * 1 mm / 7500 m/s = 0.2 us: F = 0 before t_l, (t - t_l) / 0.2 us on
  // the ramp, 1 after it.
  const double t_l = 2e-6, D = 7500.0, w = 1.5, h = 1e-3;
  EXPECT_EQ(burn_ramp(0.0, t_l, D, w, h), 0.0);
  EXPECT_EQ(burn_ramp(t_l, t_l, D, w, h), 0.0);
  EXPECT_NEAR(burn_ramp(t_l + 0.05e-6, t_l, D, w, h), 0.25, 1e-12);
  EXPECT_NEAR(burn_ramp(t_l + 0.15e-6, t_l, D, w, h), 0.75, 1e-12);
  EXPECT_EQ(burn_ramp(t_l + 0.2e-6 * (1.0 + 1e-12), t_l, D, w, h), 1.0);
  EXPECT_EQ(burn_ramp(1.0, t_l, D, w, h), 1.0);
  // Twice the width, half the fraction on the ramp.
  EXPECT_NEAR(burn_ramp(t_l + 0.15e-6, t_l, D, 3.0, h), 0.375, 1e-12);
}

TEST(ProgrammedBurn, CompressionBurnByHand) {
  // F2 = (1 - V) / (1 - V_CJ): V_CJ = 0.75 and V = 0.9 give 0.4; V >= 1 gives 0, V <= V_CJ 1.
  EXPECT_NEAR(compression_burn(0.9, 0.75), 0.4, 1e-12);
  EXPECT_EQ(compression_burn(1.0, 0.75), 0.0);
  EXPECT_EQ(compression_burn(1.3, 0.75), 0.0);
  EXPECT_EQ(compression_burn(0.75, 0.75), 1.0);
  EXPECT_EQ(compression_burn(0.6, 0.75), 1.0);
}

TEST(ProgrammedBurn, TheEarliestOfTwoPointsLightsAParticle) {
  // Points at x = 0 (t = 0, D = 8000 m/s) and x = 0.1 m (t = 2 us, the CJ velocity of Comp B).
  Particles<2> p = particles_at({{0.01, 0.0}, {0.05, 0.0}, {0.09, 0.0}, {0.05, 0.03}});
  const double D_cj = JwlEos(comp_b()).chapman_jouguet_state().velocity;  // 8026 m/s
  ASSERT_NEAR(D_cj, 8026.0, 1.0);
  std::vector<Detonation<2>> detonations(2);
  detonations[0].point = Vec<2>(0.0, 0.0);
  detonations[0].velocity = 8000.0;
  detonations[1].point = Vec<2>(0.1, 0.0);
  detonations[1].time = 2e-6;
  const ProgrammedBurn<2> burn(detonations, explosive_and_gas(), p);
  // Particle 0: 1.25 us from the first point against 2 us + 0.09 m / D_cj = 13.2 us.
  EXPECT_NEAR(p.lighting_time[0], 0.01 / 8000.0, 1e-18);
  EXPECT_EQ(p.detonation_velocity[0], 8000.0);
  // Particle 1: 6.25 us from the first against 2 us + 0.05 / 8026 = 8.23 us.
  EXPECT_NEAR(p.lighting_time[1], 6.25e-6, 1e-18);
  EXPECT_EQ(p.detonation_velocity[1], 8000.0);
  // Particle 2: 11.25 us from the first against 2 us + 0.01 / 8026 = 3.246 us: the second wins.
  EXPECT_NEAR(p.lighting_time[2], 2e-6 + 0.01 / D_cj, 1e-18);
  EXPECT_EQ(p.detonation_velocity[2], D_cj);
  // Particle 3 at (0.05, 0.03), 0.0583 m from both: 7.289 us against 2 us + 7.265 us.
  EXPECT_NEAR(p.lighting_time[3], std::hypot(0.05, 0.03) / 8000.0, 1e-18);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(p.burn_fraction[i], 0.0) << "unburnt until the first update";
  // At 5 us particle 0 has burnt (lit at 1.25 us), the others are not lit yet.
  burn.update(p, 5e-6);
  EXPECT_EQ(p.burn_fraction[0], 1.0);
  EXPECT_EQ(p.burn_fraction[1], 0.0);
  EXPECT_EQ(p.burn_fraction[2], 1.0) << "lit at 3.25 us by the second point";
  EXPECT_EQ(p.burn_fraction[3], 0.0);
}

TEST(ProgrammedBurn, LightsTheNamedBodiesOrEveryExplosive) {
  // Body 0 and body 1 are Comp B, body 2 is an inert gas.
  Particles<2> p = particles_at({{0.0, 0.0}, {0.01, 0.0}, {0.02, 0.0}});
  p.body = {0, 1, 2};
  p.material = {0, 0, 1};
  std::vector<Detonation<2>> detonations(1);
  detonations[0].point = Vec<2>(0.0, 0.0);
  detonations[0].bodies = {1};
  ProgrammedBurn<2>(detonations, explosive_and_gas(), p);
  EXPECT_EQ(p.detonation_velocity[0], 0.0) << "body 0 is not named";
  EXPECT_EQ(p.burn_fraction[0], 1.0) << "unlit products keep their full pressure";
  EXPECT_EQ(p.lighting_time[0], 0.0);
  EXPECT_GT(p.detonation_velocity[1], 8000.0);
  EXPECT_EQ(p.burn_fraction[1], 0.0);
  EXPECT_EQ(p.detonation_velocity[2], 0.0);
  EXPECT_EQ(p.burn_fraction[2], 1.0);
  // No bodies: every particle of a JWL material, none of the gas.
  detonations[0].bodies.clear();
  ProgrammedBurn<2>(detonations, explosive_and_gas(), p);
  EXPECT_GT(p.detonation_velocity[0], 0.0);
  EXPECT_GT(p.detonation_velocity[1], 0.0);
  EXPECT_EQ(p.detonation_velocity[2], 0.0);
  // No detonations at all: nothing is lit, every F is 1.
  ProgrammedBurn<2>({}, explosive_and_gas(), p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.detonation_velocity[i], 0.0);
    EXPECT_EQ(p.burn_fraction[i], 1.0);
  }
}

TEST(ProgrammedBurn, BurnFractionRampsAndNeverDecreases) {
  Particles<2> p = particles_at({{0.0, 0.0}, {0.004, 0.0}});
  std::vector<Detonation<2>> detonations(1);
  detonations[0].velocity = 8000.0;
  const ProgrammedBurn<2> burn(detonations, explosive_and_gas(), p);
  EXPECT_EQ(burn.settings().width, 1.5);
  EXPECT_TRUE(burn.settings().compression);
  // Particle 1 lights at 0.5 us and burns over 1.5 mm / 8000 m/s = 0.1875 us (at rho0: no F2).
  const double t_l = 0.5e-6, t_b = 1.5e-3 / 8000.0;
  double previous = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double t = t_l - 0.25 * t_b + k * 0.05 * t_b;
    burn.update(p, t);
    EXPECT_NEAR(p.burn_fraction[1], std::clamp((t - t_l) / t_b, 0.0, 1.0), 1e-12) << "t = " << t;
    EXPECT_GE(p.burn_fraction[1], previous);
    previous = p.burn_fraction[1];
  }
  EXPECT_EQ(p.burn_fraction[0], 1.0) << "lit at t = 0, burnt long since";
  // Half way up the ramp the smoothing length doubles (the products expand): the ramp alone
  // would fall from 0.5 to 0.25; F stays.
  Particles<2> q = particles_at({{0.004, 0.0}});
  const ProgrammedBurn<2> burn_q(detonations, explosive_and_gas(), q);
  burn_q.update(q, t_l + 0.5 * t_b);
  EXPECT_NEAR(q.burn_fraction[0], 0.5, 1e-12);
  q.h[0] *= 2.0;
  burn_q.update(q, t_l + 0.5 * t_b);
  EXPECT_NEAR(q.burn_fraction[0], 0.5, 1e-12);
  burn_q.update(q, t_l + 0.7 * t_b);  // ramp 0.35 with the larger h: F still 0.5
  EXPECT_NEAR(q.burn_fraction[0], 0.5, 1e-12);
  burn_q.update(q, t_l + 1.4 * t_b);  // ramp 0.7
  EXPECT_NEAR(q.burn_fraction[0], 0.7, 1e-12);
  // Compressed to V = 0.8: F2 = 0.2 / (1 - V_CJ) = 0.742 takes over; expanded back to V = 1, F
  // stays there.
  const double V_cj = JwlEos(comp_b()).chapman_jouguet_state().relative_volume;
  q.rho[0] = 1717.0 / 0.8;
  burn_q.update(q, t_l + 1.4 * t_b);
  EXPECT_NEAR(q.burn_fraction[0], 0.2 / (1.0 - V_cj), 1e-12);
  q.rho[0] = 1717.0;
  burn_q.update(q, t_l + 1.4 * t_b);
  EXPECT_NEAR(q.burn_fraction[0], 0.2 / (1.0 - V_cj), 1e-12);
  // A particle no detonation lights is left alone.
  Particles<2> inert = particles_at({{0.0, 0.0}});
  const ProgrammedBurn<2> none({}, explosive_and_gas(), inert);
  inert.burn_fraction[0] = 0.3;
  none.update(inert, 1.0);
  EXPECT_EQ(inert.burn_fraction[0], 0.3);
}

TEST(ProgrammedBurn, CompressionBurnsAheadOfTheFront) {
  // A particle 10 cm from the point (lit at 12.5 us) compressed to V = 0.9 at t = 0: F = F2.
  const double V_cj = JwlEos(comp_b()).chapman_jouguet_state().relative_volume;
  ASSERT_NEAR(V_cj, 0.7306, 1e-3);
  Particles<2> p = particles_at({{0.1, 0.0}});
  p.rho[0] = 1717.0 / 0.9;
  std::vector<Detonation<2>> detonations(1);
  detonations[0].velocity = 8000.0;
  const ProgrammedBurn<2> burn(detonations, explosive_and_gas(), p);
  burn.update(p, 0.0);
  EXPECT_NEAR(p.burn_fraction[0], 0.1 / (1.0 - V_cj), 1e-12);  // 0.371
  // Without the compression burn only the front lights it.
  Particles<2> q = particles_at({{0.1, 0.0}});
  q.rho[0] = 1717.0 / 0.9;
  const ProgrammedBurn<2> front_only(detonations, explosive_and_gas(), q, {1.5, false});
  front_only.update(q, 0.0);
  EXPECT_EQ(q.burn_fraction[0], 0.0);
  front_only.update(q, 12.5e-6 + 0.5 * 1.5e-3 / 8000.0);
  EXPECT_NEAR(q.burn_fraction[0], 0.5, 1e-12);
  // An explosive no detonation lights is not burnt by compression either: it is all products.
  Particles<2> unlit = particles_at({{0.1, 0.0}});
  unlit.rho[0] = 1717.0 / 0.9;
  const ProgrammedBurn<2> none({}, explosive_and_gas(), unlit);
  none.update(unlit, 0.0);
  EXPECT_EQ(unlit.burn_fraction[0], 1.0);
}

TEST(ProgrammedBurn, PressureIsTheBurntFractionOfTheProducts) {
  const std::vector<Material> materials = explosive_and_gas();
  Particles<2> p = particles_at({{0.0, 0.0}, {0.004, 0.0}, {0.1, 0.0}});
  p.material[2] = 1;
  p.rho[2] = 1.2;
  p.e[2] = 2e5;
  p.rho[1] = 1.2 * 1717.0;  // compressed ahead of the front
  std::vector<Detonation<2>> detonations(1);
  detonations[0].velocity = 8000.0;
  const ProgrammedBurn<2> burn(detonations, materials, p, {1.5, false});  // F1 only
  burn.update(p, 0.5e-6 + 0.4 * 1.5e-3 / 8000.0);
  ASSERT_NEAR(p.burn_fraction[1], 0.4, 1e-12);
  update_thermodynamic_state(materials, p);
  const JwlEos jwl(comp_b());
  const auto burnt = jwl.evaluate(1717.0, 8.5e9 / 1717.0);  // 11.86 GPa at constant volume
  const auto partly = jwl.evaluate(1.2 * 1717.0, 8.5e9 / 1717.0);
  EXPECT_NEAR(p.p[0], burnt.p, 1e-12 * burnt.p);
  EXPECT_NEAR(p.p[1], 0.4 * partly.p, 1e-12 * partly.p);
  EXPECT_EQ(p.c[1], partly.c) << "the products' c before the burn is complete";
  EXPECT_NEAR(p.p[2], 0.4 * 1.2 * 2e5, 1e-9) << "an inert gas is not scaled";
  EXPECT_NEAR(burnt.p, 11.8638e9, 1e5);  // by hand: 7.915 + 0.977 + 0.35 * 8.5 GPa
  // Before the front arrives: no pressure, the products' sound speed.
  Particles<2> fresh = p;
  const ProgrammedBurn<2> relit(detonations, materials, fresh, {1.5, false});
  update_thermodynamic_state(materials, fresh);
  EXPECT_EQ(fresh.p[1], 0.0);
  EXPECT_EQ(fresh.c[1], partly.c);
}

TEST(ProgrammedBurn, RefusesImpossibleDetonations) {
  const std::vector<Material> materials = explosive_and_gas();
  Particles<2> p = particles_at({{0.0, 0.0}, {0.01, 0.0}});
  p.body = {0, 1};
  p.material = {0, 1};
  std::vector<Detonation<2>> detonations(1);
  detonations[0].bodies = {1};
  EXPECT_THROW(ProgrammedBurn<2>(detonations, materials, p), std::invalid_argument)
      << "body 1 is a gas";
  detonations[0].bodies = {2};
  EXPECT_THROW(ProgrammedBurn<2>(detonations, materials, p), std::invalid_argument) << "no body 2";
  detonations[0].bodies = {0};
  for (const double D : {0.0, -8000.0, std::nan("")}) {
    detonations[0].velocity = D;
    EXPECT_THROW(ProgrammedBurn<2>(detonations, materials, p), std::invalid_argument) << D;
  }
  detonations[0].velocity.reset();
  detonations[0].time = std::nan("");
  EXPECT_THROW(ProgrammedBurn<2>(detonations, materials, p), std::invalid_argument);
  detonations[0].time = 0.0;
  EXPECT_THROW(ProgrammedBurn<2>(detonations, materials, p, {0.0, true}), std::invalid_argument)
      << "zero burn width";
  // Without E0 there is no CJ velocity to default to; with a velocity it lights.
  std::vector<Material> inert_products = materials;
  JwlParameters no_energy = comp_b();
  no_energy.E0 = 0.0;
  inert_products[0].eos = std::make_shared<JwlEos>(no_energy);
  EXPECT_THROW(ProgrammedBurn<2>(detonations, inert_products, p), std::invalid_argument);
  detonations[0].velocity = 7000.0;
  ProgrammedBurn<2>(detonations, inert_products, p);
  EXPECT_EQ(p.detonation_velocity[0], 7000.0);
}

}  // namespace
}  // namespace shard
