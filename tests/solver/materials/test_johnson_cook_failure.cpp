// Johnson-Cook fracture (materials/johnson_cook_failure.hpp): the strain to fracture against hand
// values and its bounds, the damage as the sum of d eps_p / eps_f along a loading path, and a
// failed particle that carries compression only.

#include <gtest/gtest.h>

#include <cmath>

#include "shard/materials/material_library.hpp"
#include "shard/materials/strength_update.hpp"

namespace shard {
namespace {

/// OFHC copper's constants of Johnson & Cook 1985 as commonly quoted, used here as numbers only.
JohnsonCookFailureParameters copper_like() {
  JohnsonCookFailureParameters f;
  f.D1 = 0.54;
  f.D2 = 4.89;
  f.D3 = -3.03;
  f.D4 = 0.014;
  f.D5 = 1.12;
  f.reference_strain_rate = 1.0;
  f.room_temperature = 298.0;
  f.melt_temperature = 1356.0;
  return f;
}

TEST(JohnsonCookFailure, FailureStrainAgainstHandValues) {
  const JohnsonCookFailureParameters f = copper_like();
  // Uniaxial tension, sigma* = 1/3, at 100/s and room temperature:
  // (0.54 + 4.89 e^-1.01) (1 + 0.014 ln 100) = 2.321031 * 1.064472 = 2.470673.
  EXPECT_NEAR(f.failure_strain(-1e8, 3e8, 100.0, 298.0), 2.470673, 1e-6);
  // Half way to melting: times 1 + 1.12 / 2.
  EXPECT_NEAR(f.failure_strain(-1e8, 3e8, 100.0, 827.0), 3.854250, 1e-6);
  // Bounds: sigma* beyond 1.5 is 1.5; a rate below the reference is the reference; below room
  // temperature is room temperature.
  EXPECT_EQ(f.failure_strain(-9e8, 3e8, 1.0, 298.0), f.failure_strain(-4.5e8, 3e8, 1.0, 298.0));
  EXPECT_EQ(f.failure_strain(-1e8, 3e8, 1e-3, 298.0), f.failure_strain(-1e8, 3e8, 1.0, 298.0));
  EXPECT_EQ(f.failure_strain(-1e8, 3e8, 1.0, 100.0), f.failure_strain(-1e8, 3e8, 1.0, 298.0));
  // Compression raises the strain to fracture (D3 < 0).
  EXPECT_GT(f.failure_strain(3e8, 3e8, 1.0, 298.0), f.failure_strain(-3e8, 3e8, 1.0, 298.0));
  // A negative fit is failure at once, never a division by zero.
  JohnsonCookFailureParameters brittle = f;
  brittle.D1 = -10.0;
  EXPECT_EQ(brittle.failure_strain(-3e8, 3e8, 1.0, 298.0), 1e-12);
  JohnsonCookFailureParameters bad = f;
  bad.melt_temperature = 200.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(JohnsonCookFailure, DamageSumsThePlasticIncrementsAndAFailedParticleHoldsOnlyCompression) {
  MaterialPreset steel = find_material_preset("4340-steel");
  Material material = make_material(steel, "steel");
  JohnsonCookFailureParameters f = copper_like();
  f.reference_strain_rate = steel.strength.value("reference_strain_rate");
  f.room_temperature = steel.strength.value("room_temperature");
  f.melt_temperature = steel.strength.value("melt_temperature");
  material.failure = f;
  const std::vector<Material> materials{material};

  Particles<3> p;
  p.resize(1);
  p.m[0] = 1e-6;
  p.rho[0] = steel.density;
  p.T[0] = 298.0;
  double expected = 0.0;
  int steps = 0;
  for (; steps < 100000 && p.D_f[0] < 1.0; ++steps) {
    // A uniaxial-tension deviator beyond the yield surface, at a tensile pressure.
    const double trial = 1.5 * (steel.strength.value("A") + steel.strength.value("B"));
    p.S[0] = Mat<3>::Zero();
    p.S[0](0, 0) = 2.0 / 3.0 * trial;
    p.S[0](1, 1) = p.S[0](2, 2) = -1.0 / 3.0 * trial;
    p.p[0] = -0.2e9;
    const double eps_before = p.eps_p[0], T_before = p.T[0];  // the damage takes T before heating
    return_to_yield_surface(materials, p, 1e-7, true);
    const double d_eps_p = p.eps_p[0] - eps_before;
    ASSERT_GT(d_eps_p, 0.0);
    expected += d_eps_p / f.failure_strain(p.p[0], p.sigma_eq[0], p.eps_p_rate[0], T_before);
    ASSERT_NEAR(p.D_f[0], expected, 1e-12 * expected);
  }
  ASSERT_GE(p.D_f[0], 1.0);
  EXPECT_GT(steps, 5);
  // Failed: the deviator is removed and stays zero; tension is cut, compression is kept.
  p.S[0](0, 0) = 1e9;
  return_to_yield_surface(materials, p, 1e-7, true);
  EXPECT_TRUE(p.S[0].isZero(0.0));
  EXPECT_EQ(p.sigma_eq[0], 0.0);
  p.rho[0] = 0.99 * steel.density;
  p.e[0] = 0.0;
  update_thermodynamic_state(materials, p);
  EXPECT_EQ(p.p[0], 0.0);
  p.rho[0] = 1.01 * steel.density;
  update_thermodynamic_state(materials, p);
  EXPECT_GT(p.p[0], 1e8);
  set_deviatoric_stress_rate(materials, p);
  EXPECT_TRUE(p.dS[0].isZero(0.0));
}

}  // namespace
}  // namespace shard
