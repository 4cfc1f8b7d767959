// Grady-Kipp tensile damage (damage/grady_kipp_model.hpp, damage/flaw_damage.hpp): the Weibull
// thresholds, the growth law and its cap against hand values, the flaws a body is seeded with
// (every particle has one, the set is exactly eps_j for j = 1..N_f, by volume, reproducible and
// independent of the particle order), and the effective stress of a damaged particle.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "shard/damage/flaw_damage.hpp"
#include "shard/damage/grady_kipp_model.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/materials/strength_update.hpp"

namespace shard {
namespace {

GradyKippParameters basalt_flaws() {
  GradyKippParameters model;
  model.weibull_k = 4e35;  // 1/m^3, Benz & Asphaug 1999 (4e29 cm^-3)
  model.weibull_m = 9.0;
  return model;
}

Material brittle_basalt() {
  Material material = make_material(find_material_preset("basalt"), "basalt");
  material.tensile_damage = basalt_flaws();
  return material;
}

/// n particles of basalt in one body, spacing dx, volume dx^Dim each (the first `heavy` of them
/// with twice the volume), ids in reverse order of the index.
template <int Dim>
Particles<Dim> basalt_particles(std::size_t n, double dx, std::size_t heavy = 0) {
  Particles<Dim> p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i](0) = dx * static_cast<double>(i);
    p.rho[i] = 2700.0;
    p.m[i] = 2700.0 * std::pow(dx, Dim) * (i < heavy ? 2.0 : 1.0);
    p.h[i] = 1.3 * dx;
    p.id[i] = static_cast<std::int64_t>(n - i);
  }
  return p;
}

TEST(GradyKippModel, ThresholdsInvertTheWeibullLaw) {
  const GradyKippParameters model = basalt_flaws();
  const double V = 1e-6;  // m^3
  // The j-th weakest of k V eps^m flaws: k V eps_j^m = j.
  for (const double j : {1.0, 7.0, 1000.0}) {
    const double eps = flaw_threshold(model, j, V);
    EXPECT_NEAR(model.weibull_k * V * std::pow(eps, model.weibull_m), j, 1e-12 * j);
  }
  // Basalt, 1 cm^3: the weakest flaw at (1 / 4e29)^(1/9) = 5.65e-4.
  EXPECT_NEAR(flaw_threshold(model, 1.0, 1e-6), std::pow(0.25e-29, 1.0 / 9.0), 1e-15);
  EXPECT_NEAR(youngs_modulus(26.7e9, 22.7e9), 9 * 26.7e9 * 22.7e9 / (3 * 26.7e9 + 22.7e9), 1.0);
}

TEST(GradyKippModel, OneFlawGrowsTheDimRootOfDamageAtTheCrackSpeed) {
  const double c_g = 1600.0, R_s = 2e-3, dt = 1e-8;
  // D^(1/d) = c_g t / R_s while below the cap (one flaw of one: the cap is 1).
  double D1 = 0.0, D2 = 0.0, D3 = 0.0;
  for (int step = 1; step <= 100; ++step) {
    D1 = grown_damage<1>(D1, 1, 1, c_g, R_s, dt);
    D2 = grown_damage<2>(D2, 1, 1, c_g, R_s, dt);
    D3 = grown_damage<3>(D3, 1, 1, c_g, R_s, dt);
    const double root = c_g * step * dt / R_s;
    ASSERT_NEAR(D1, root, 1e-14);
    ASSERT_NEAR(D2, root * root, 1e-14);
    ASSERT_NEAR(D3, root * root * root, 1e-14);
  }
  // Three active flaws grow it three times as fast.
  EXPECT_NEAR(grown_damage<3>(0.0, 3, 3, c_g, R_s, 10 * dt), std::pow(0.24, 3), 1e-14);
  // Capped at n_a / n_t, then at 1; no flaw active: no growth; D never falls.
  EXPECT_DOUBLE_EQ(grown_damage<3>(0.01, 2, 8, c_g, R_s, 1.0), 0.25);
  EXPECT_EQ(grown_damage<3>(0.5, 8, 8, c_g, R_s, 1.0), 1.0);
  EXPECT_EQ(grown_damage<3>(0.3, 0, 8, c_g, R_s, 1.0), 0.3);
  EXPECT_EQ(grown_damage<2>(0.3, 1, 8, c_g, R_s, 1.0), 0.3);  // above its cap 1/8 already
}

TEST(GradyKippModel, ParametersAreValidated) {
  GradyKippParameters model = basalt_flaws();
  EXPECT_NO_THROW(model.validate());
  model.weibull_m = 0.0;
  EXPECT_THROW(model.validate(), std::invalid_argument);
  model = basalt_flaws();
  model.crack_speed_factor = 1.5;
  EXPECT_THROW(model.validate(), std::invalid_argument);
  Material fluid = make_material(find_material_preset("water"), "water");
  fluid.tensile_damage = basalt_flaws();
  EXPECT_THROW(FlawDamage<1>({fluid}, basalt_particles<1>(4, 1e-3), 2.0), std::invalid_argument);
}

TEST(FlawDamage, SeedsEveryParticleWithTheWeibullFlawsOfItsBody) {
  const std::size_t n = 2000;
  const double dx = 1e-3;
  const Particles<3> p = basalt_particles<3>(n, dx);
  const FlawDamage<3> flaws({brittle_basalt()}, p, 2.0);
  ASSERT_TRUE(flaws.active());
  std::vector<double> all;
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = flaws.thresholds(i);
    ASSERT_FALSE(t.empty()) << "particle " << i << " has no flaw";
    EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
    all.insert(all.end(), t.begin(), t.end());
  }
  // The set is exactly eps_j, j = 1..N_f, for the body's volume.
  std::sort(all.begin(), all.end());
  const double V = n * dx * dx * dx;
  for (std::size_t j = 0; j < all.size(); ++j) {
    const double expected = flaw_threshold(basalt_flaws(), static_cast<double>(j + 1), V);
    ASSERT_NEAR(all[j], expected, 1e-13 * expected) << j;  // V summed particle by particle
  }
  // Until every particle has one: the coupon collector's N H_N = 16 408 on average, with a
  // standard deviation of pi N / sqrt(6) = 2 565.
  const double harmonic = std::log(static_cast<double>(n)) + 0.5772;
  EXPECT_NEAR(static_cast<double>(all.size()), n * harmonic, 4.0 * 3.1416 * n / std::sqrt(6.0));
}

TEST(FlawDamage, DrawsFlawsByVolumeReproduciblyAndIndependentlyOfTheOrder) {
  const std::size_t n = 4000;
  Particles<2> p = basalt_particles<2>(n, 1e-3, n / 2);  // half of them twice as large
  const std::vector<Material> materials{brittle_basalt()};
  const FlawDamage<2> flaws(materials, p, 2.0);
  std::size_t heavy = 0, light = 0;
  for (std::size_t i = 0; i < n; ++i)
    (i < n / 2 ? heavy : light) += flaws.thresholds(i).size();
  // Each flaw lands on a large particle with probability 2/3 (beyond those that go to the last
  // uncovered particles): a ratio near 2.
  EXPECT_NEAR(static_cast<double>(heavy) / static_cast<double>(light), 2.0, 0.2);

  // Reversed particle order, same ids: each id keeps its flaws.
  Particles<2> reversed = p;
  std::vector<std::size_t> order(n);
  std::iota(order.rbegin(), order.rend(), std::size_t{0});
  reversed.permute(order);
  const FlawDamage<2> again(materials, reversed, 2.0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto a = flaws.thresholds(order[k]), b = again.thresholds(k);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "particle " << k;
  }
  // A reorder during the run moves the flaws with their particles.
  FlawDamage<2> moved = flaws;
  moved.on_reorder(order);
  for (std::size_t k = 0; k < n; ++k) {
    const auto a = moved.thresholds(k), b = again.thresholds(k);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "particle " << k;
  }
  // Another seed, other flaws.
  std::vector<Material> reseeded = materials;
  reseeded[0].tensile_damage->seed = 7;
  const FlawDamage<2> other(reseeded, p, 2.0);
  std::size_t same = 0;
  for (std::size_t i = 0; i < n; ++i)
    same += flaws.thresholds(i).size() == other.thresholds(i).size() &&
            flaws.thresholds(i).front() == other.thresholds(i).front();
  EXPECT_LT(same, n / 10);
}

TEST(FlawDamage, ActivatesByTheLocalStrainAndCarriesTheIntactStress) {
  const std::vector<Material> materials{brittle_basalt()};
  const double dx = 1e-2;
  Particles<3> p = basalt_particles<3>(1, dx);
  const FlawDamage<3> flaws(materials, p, 2.0);
  ASSERT_EQ(flaws.thresholds(0).size(), 1u);  // one particle: the first flaw covers it
  const double eps_1 = flaws.thresholds(0)[0];
  EXPECT_EQ(eps_1, flaw_threshold(basalt_flaws(), 1.0, dx * dx * dx));

  const double K = 26.7e9, G = 22.7e9, E = youngs_modulus(K, G);
  // A hydrostatic tension: sigma_t = -p. At a strain just below eps_1 nothing happens.
  p.e[0] = 0.0;
  p.rho[0] = 2700.0 * (1.0 - 0.999 * eps_1 * E / K);
  update_thermodynamic_state(materials, p);
  EXPECT_NEAR(-p.p[0] / E, 0.999 * eps_1, 1e-9 * eps_1);
  const double dt = 1e-8;
  flaws.advance(materials, p, dt);
  EXPECT_EQ(p.flaws_active[0], 0);
  EXPECT_EQ(p.D_t[0], 0.0);
  // Beyond it, with a deviator as well: D^(1/3) = 0.4 c_l dt / (2 h) after one step.
  p.rho[0] = 2700.0 * (1.0 - 1.2 * eps_1 * E / K);
  update_thermodynamic_state(materials, p);
  p.S[0] = Mat<3>::Zero();
  p.S[0](0, 0) = -2e6;
  p.S[0](1, 1) = 2e6;
  const Mat<3> S_before = p.S[0];
  const double p_before = p.p[0];
  // The linear EOS's c = sqrt(K / rho0), with the shear wave term at rho.
  const double c_l = std::sqrt(K / 2700.0 + 4.0 * G / (3.0 * p.rho[0]));
  ASSERT_NEAR(p.c[0], c_l, 1e-9 * c_l);
  flaws.advance(materials, p, dt);
  EXPECT_EQ(p.flaws_active[0], 1);
  const double D = std::pow(0.4 * c_l * dt / (2.0 * p.h[0]), 3);
  EXPECT_NEAR(p.D_t[0], D, 1e-12 * D);
  EXPECT_NEAR(p.p[0], (1.0 - D) * p_before, 1e-12 * std::abs(p_before));
  EXPECT_TRUE(p.S[0].isApprox((1.0 - D) * S_before, 1e-14));
  // The EOS again: the tension is carried by the intact part, a compression in full.
  const double tension = p.p[0];
  update_thermodynamic_state(materials, p);
  EXPECT_NEAR(p.p[0], tension, 1e-9 * std::abs(tension));
  p.rho[0] = 2700.0 * 1.001;
  update_thermodynamic_state(materials, p);
  EXPECT_NEAR(p.p[0], K * 0.001, 1e-6 * K * 0.001);
  // The intact part's elastic rate and yield: dS scales with 1 - D, the return caps S at
  // (1 - D) Y0.
  p.L[0] = Mat<3>::Zero();
  p.L[0](0, 0) = 1e3;
  p.S[0].setZero();
  set_deviatoric_stress_rate(materials, p);
  EXPECT_NEAR(p.dS[0](0, 0), (1.0 - D) * 2.0 * G * 1e3 * 2.0 / 3.0, 1e-6 * G);
  p.S[0] = Mat<3>::Zero();
  p.S[0](0, 0) = 4e9;
  p.S[0](1, 1) = p.S[0](2, 2) = -2e9;  // sigma_eq = 6 GPa > Y0 = 3.5 GPa
  return_to_yield_surface(materials, p, dt, true);
  EXPECT_NEAR(p.sigma_eq[0], (1.0 - D) * 3.5e9, 1e-6 * 3.5e9);

  // Held in tension, it fails: S = 0, no tension, no shear rate.
  p.rho[0] = 2700.0 * (1.0 - 1.2 * eps_1 * E / K);
  int steps = 0;
  for (; steps < 5000 && p.D_t[0] < 1.0; ++steps) {
    update_thermodynamic_state(materials, p);
    flaws.advance(materials, p, dt);
  }
  EXPECT_EQ(p.D_t[0], 1.0);
  EXPECT_NEAR(steps, 2.0 * p.h[0] / (0.4 * c_l * dt), 2.0);
  EXPECT_TRUE(p.S[0].isZero(0.0));
  update_thermodynamic_state(materials, p);
  EXPECT_EQ(p.p[0], 0.0);
  set_deviatoric_stress_rate(materials, p);
  EXPECT_TRUE(p.dS[0].isZero(0.0));
}

TEST(FlawDamage, TheCapKeepsAParticleWithFewActiveFlawsPartlyIntact) {
  const std::vector<Material> materials{brittle_basalt()};
  Particles<1> p = basalt_particles<1>(50, 1e-3);
  const FlawDamage<1> flaws(materials, p, 2.0);
  // The particle with the most flaws, strained between its first and second threshold.
  std::size_t i = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (flaws.thresholds(k).size() > flaws.thresholds(i).size()) i = k;
  const auto t = flaws.thresholds(i);
  ASSERT_GE(t.size(), 3u);
  const double K = 26.7e9, G = 22.7e9, E = youngs_modulus(K, G);
  const double strain = 0.5 * (t[0] + t[1]);
  for (int step = 0; step < 200; ++step) {
    p.e[i] = 0.0;
    p.rho[i] = 2700.0 * (1.0 - strain * E / K);  // 1D: sigma_t = -p (S = 0)
    p.S[i].setZero();
    update_thermodynamic_state(materials, p);
    flaws.advance(materials, p, 1e-6);
  }
  EXPECT_EQ(p.flaws_active[i], 1);
  EXPECT_DOUBLE_EQ(p.D_t[i], 1.0 / static_cast<double>(t.size()));
}

}  // namespace
}  // namespace shard
