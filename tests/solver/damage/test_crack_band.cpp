// The crack band's law of one particle (damage/crack_band.hpp): no damage below the strength, the
// linear softening of (1 - d) s to zero at s_f, whose area is G_c / w, secant unloading, the
// snap-back bound, the softened stress that keeps compression; and the package's side
// (damage/pair_damage.hpp): a bond breaks once both its particles have failed, the fragments see
// the crack, and a formulation that does not soften the particles' stress is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "shard/damage/crack_band.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/elastic_material.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

PairDamageModel band(double strength, double fracture_energy) {
  PairDamageModel model;
  model.strength = strength;
  model.evolution = PairDamageEvolution::crack_band;
  model.fracture_energy = fracture_energy;
  return model;
}

constexpr double kModulus = 115e9;  // Pa, M
constexpr double kH = 1.3e-4;       // m

TEST(CrackBand, SoftensLinearlyFromTheStrengthToTheFailureStress) {
  const PairDamageModel model = band(200e6, 300.0);
  const double w = kCrackBandWidth * kH;
  const double s_f = 2.0 * kModulus * 300.0 / (w * 200e6);
  CrackBandState state;
  EXPECT_FALSE(advance_crack_band(model, state, 199e6, kModulus, kH));
  EXPECT_EQ(state.damage, 0.0);
  EXPECT_EQ(state.failure_stress, 0.0);
  EXPECT_FALSE(advance_crack_band(model, state, -1e9, kModulus, kH));  // compression
  EXPECT_EQ(state.damage, 0.0);
  advance_crack_band(model, state, 200e6, kModulus, kH);
  EXPECT_DOUBLE_EQ(state.failure_stress, s_f);
  EXPECT_EQ(state.damage, 0.0);
  // The traction (1 - d) s on the line from (sigma_t, sigma_t) to (s_f, 0).
  for (const double f : {0.1, 0.5, 0.9}) {
    const double s = 200e6 + f * (s_f - 200e6);
    EXPECT_TRUE(advance_crack_band(model, state, s, kModulus, kH));
    EXPECT_NEAR((1.0 - state.damage) * s, 200e6 * (1.0 - f), 1e-6 * 200e6) << f;
  }
  // Unloading keeps d (the secant), reloading below kappa does not raise it.
  const double d = state.damage;
  EXPECT_FALSE(advance_crack_band(model, state, 0.0, kModulus, kH));
  EXPECT_FALSE(advance_crack_band(model, state, 0.5 * s_f, kModulus, kH));
  EXPECT_EQ(state.damage, d);
  advance_crack_band(model, state, s_f, kModulus, kH);
  EXPECT_EQ(state.damage, 1.0);
  EXPECT_FALSE(advance_crack_band(model, state, 10.0 * s_f, kModulus, kH));
}

TEST(CrackBand, TheAreaUnderTheCurveTimesTheBandWidthIsTheFractureEnergy) {
  for (const double G_c : {50.0, 300.0, 3000.0}) {  // above the snap-back bound, 36 J/m^2
    const PairDamageModel model = band(200e6, G_c);
    CrackBandState state;
    // integral (1 - d) s ds / M over a monotone loading, by the midpoint rule.
    const double s_end = 2.0 * 2.0 * kModulus * G_c / (kCrackBandWidth * kH * 200e6);
    const int n = 200000;
    double energy = 0.0;
    for (int k = 0; k < n; ++k) {
      const double s = (k + 0.5) * s_end / n;
      advance_crack_band(model, state, s, kModulus, kH);
      energy += (1.0 - state.damage) * s * (s_end / n) / kModulus;
    }
    EXPECT_EQ(state.damage, 1.0);
    EXPECT_NEAR(energy * kCrackBandWidth * kH, G_c, 1e-3 * G_c) << G_c;
  }
}

TEST(CrackBand, BelowTheSnapBackBoundAParticleFailsAtOnce) {
  // G_c < w sigma_t^2 / (2 M): s_f would be below sigma_t.
  const double G_c = 0.5 * kCrackBandWidth * kH * 200e6 * 200e6 / (2.0 * kModulus);
  const PairDamageModel model = band(200e6, G_c);
  CrackBandState state;
  advance_crack_band(model, state, 200e6, kModulus, kH);
  EXPECT_EQ(state.failure_stress, 200e6);
  EXPECT_EQ(state.damage, 1.0);
}

TEST(CrackBand, TheSoftenedStressKeepsCompressionAndScalesTension) {
  Mat<2> S;
  S << 1e8, 2e7, 2e7, -1e8;
  const Mat<2> none = crack_band_stress<2>(S, -5e7, 1e6, 0.0);
  EXPECT_EQ(none, Mat<2>(S - (-5e7 + 1e6) * Mat<2>::Identity()));  // bit for bit without damage
  const Mat<2> tension = crack_band_stress<2>(S, -5e7, 1e6, 0.75);
  EXPECT_EQ(tension, Mat<2>(0.25 * S - (0.25 * -5e7 + 1e6) * Mat<2>::Identity()));
  const Mat<2> compression = crack_band_stress<2>(S, 5e7, 0.0, 1.0);
  EXPECT_EQ(compression, Mat<2>(-5e7 * Mat<2>::Identity()));
  EXPECT_NEAR(largest_principal<2>(S), std::sqrt(1e16 + 4e14), 1.0);
  EXPECT_EQ(largest_principal<1>(Mat<1>::Constant(3.0)), 3.0);
}

/// A 1D bar of 40 particles (dx = 0.1 mm, h = 1.3 dx) of the crack band, pulled apart.
Model<1> pulled_bar(FormulationKind formulation) {
  Model<1> model;
  model.particles = testing::lattice_particles<1>(40, 1e-4, 1.3, 2703.0);
  Material bar = testing::elastic_material("bar", 2703.0, 78.4e9, 27.6e9);
  bar.pair_damage = band(200e6, 300.0);
  model.materials = {bar};
  model.formulation = formulation;
  model.formulation_settings.viscosity.type = ArtificialViscosityType::none;
  model.smoothing_length.variable = false;
  for (std::size_t i = 0; i < model.particles.size(); ++i) {
    model.particles.v[i][0] = model.particles.x[i][0] < 2e-3 ? -30.0 : 30.0;
    model.particles.T[i] = 298.0;
  }
  model.end_time = 3e-6;
  return model;
}

TEST(CrackBand, ABondBreaksOnceBothItsParticlesHaveFailed) {
  Simulation<1> simulation(pulled_bar(FormulationKind::cnsph));
  while (!simulation.finished())
    simulation.step();
  const auto& damage = simulation.package<PairDamage<1>>();
  ASSERT_TRUE(damage.has_crack_band());
  const auto d = damage.particle_damage();
  const auto D = damage.bond_damage();
  const auto& bonds = damage.bonds();
  std::size_t broken = 0;
  for (std::size_t i = 0; i < bonds.particle_count(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k) {
      const std::size_t j = bonds.neighbours[k];
      EXPECT_EQ(D[k] >= 1.0, d[i] >= 1.0 && d[j] >= 1.0) << i << " " << j;
      broken += D[k] >= 1.0 ? 1 : 0;
    }
  EXPECT_GT(broken, 0u) << "the bar did not break";
  // The fragment search sees the crack: two halves. The bonds left across it, of particles that
  // did not fail, no longer join once the opening takes them beyond the kernel support (at 1 us,
  // an opening of about 0.6 dx, they still did).
  EXPECT_EQ(find_fragments(simulation.particles(), bonds, D, Kernel<1>::support()).fragments.size(),
            2u);
}

TEST(CrackBand, AFormulationThatDoesNotSoftenTheStressIsRefused) {
  EXPECT_THROW(Simulation<1>(pulled_bar(FormulationKind::moving_referential)),
               std::invalid_argument);
  EXPECT_NO_THROW(Simulation<1>(pulled_bar(FormulationKind::standard)));
}

}  // namespace
}  // namespace shard
