// The Tillotson EOS against values computed by hand from its three forms, the continuity of p
// where the forms meet, the sound speed against finite differences along an isentrope, its floors,
// the far-expanded ideal-gas limit, and the inverse for a body's initial pressure.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "shard/materials/tillotson_eos.hpp"
#include "support/isentrope.hpp"

namespace shard {
namespace {

using Region = TillotsonEos::Region;

// Aluminium for hypervelocity impact, docs/validation.md, case F4 (miluphcuda aluminum.till.cfg).
TillotsonParameters aluminium() {
  TillotsonParameters q;
  q.reference_density = 2700.0;
  q.A = 75.2e9;
  q.B = 65.0e9;
  q.E0 = 5.0e6;
  q.E_iv = 3.0e6;
  q.E_cv = 13.9e6;
  q.a = 0.5;
  q.b = 1.63;
  q.alpha = 5.0;
  q.beta = 5.0;
  return q;
}

using testing::isentropic_dp_drho;

TEST(TillotsonEos, ZeroPressureAtTheReferenceState) {
  const TillotsonEos eos(aluminium());
  const auto state = eos.evaluate(2700.0, 0.0);
  EXPECT_EQ(state.p, 0.0);
  // c^2 = dp/drho = A / rho0 there: the bulk sound speed sqrt(75.2e9 / 2700) = 5277.5 m/s.
  EXPECT_NEAR(state.c, std::sqrt(75.2e9 / 2700.0), 1e-9);
  EXPECT_NEAR(state.c, 5277.5, 0.1);
}

TEST(TillotsonEos, PressureInCompression) {
  const TillotsonEos eos(aluminium());
  // rho = 1.2 rho0 = 3240: eta = 1.2, mu = 0.2, e = 1e6: x = 1e6 / (5e6 * 1.44) = 0.138889;
  // p = (0.5 + 1.63 / (x + 1)) 3240 * 1e6 + 75.2e9 * 0.2 + 65e9 * 0.04 = 2.38972e10 Pa
  const double x = 1e6 / (5e6 * 1.44);
  const double expected = (0.5 + 1.63 / (x + 1.0)) * 3240.0 * 1e6 + 75.2e9 * 0.2 + 65e9 * 0.04;
  EXPECT_EQ(eos.region(3240.0, 1e6), Region::compressed_or_cold);
  EXPECT_NEAR(eos.evaluate(3240.0, 1e6).p, expected, 1e-12 * expected);
  EXPECT_NEAR(expected, 2.389715122e10, 1e2);
  // Compression stays on p_c whatever e: at e = 20 MJ/kg > E_cv.
  const double x2 = 20e6 / (5e6 * 1.44);
  const double hot = (0.5 + 1.63 / (x2 + 1.0)) * 3240.0 * 20e6 + 75.2e9 * 0.2 + 65e9 * 0.04;
  EXPECT_EQ(eos.region(3240.0, 20e6), Region::compressed_or_cold);
  EXPECT_NEAR(eos.evaluate(3240.0, 20e6).p, hot, 1e-12 * hot);
}

TEST(TillotsonEos, PressureInColdExpansion) {
  const TillotsonEos eos(aluminium());
  // rho = 0.9 rho0 = 2430, e = 1e6 < E_iv: the compressed form, with mu = -0.1:
  // x = 1e6 / (5e6 * 0.81); p = (0.5 + 1.63 / (x + 1)) 2430e6 - 75.2e9 * 0.1 + 65e9 * 0.01
  //   = -2.47844e9 Pa
  const double x = 1e6 / (5e6 * 0.81);
  const double expected = (0.5 + 1.63 / (x + 1.0)) * 2430.0 * 1e6 - 7.52e9 + 0.65e9;
  EXPECT_EQ(eos.region(2430.0, 1e6), Region::compressed_or_cold);
  EXPECT_NEAR(eos.evaluate(2430.0, 1e6).p, expected, 1e-12 * std::abs(expected));
  EXPECT_NEAR(expected, -2.478436634e9, 1e1);
}

TEST(TillotsonEos, PressureInHotExpansion) {
  const TillotsonEos eos(aluminium());
  // rho = 0.5 rho0 = 1350, e = 20e6 > E_cv: z = rho0 / rho - 1 = 1, mu = -0.5,
  // x = 20e6 / (5e6 * 0.25) = 16:
  // p = 0.5 * 1350 * 20e6 + (1.63 * 1350 * 20e6 / 17 - 0.5 * 75.2e9 exp(-5)) exp(-5)
  //   = 1.35157e10 Pa
  const double expected =
      0.5 * 1350.0 * 20e6 +
      (1.63 * 1350.0 * 20e6 / 17.0 - 0.5 * 75.2e9 * std::exp(-5.0)) * std::exp(-5.0);
  EXPECT_EQ(eos.region(1350.0, 20e6), Region::hot_expanded);
  EXPECT_NEAR(eos.evaluate(1350.0, 20e6).p, expected, 1e-12 * expected);
  EXPECT_NEAR(expected, 1.351573632e10, 1e2);
}

TEST(TillotsonEos, PressureInThePartlyVaporizedRegionIsLinearInE) {
  const TillotsonEos eos(aluminium());
  // rho = 0.8 rho0 = 2160, e = 8e6: mu = -0.2, z = 0.25, x = 8e6 / (5e6 * 0.64) = 2.5;
  // p_c = (0.5 + 1.63 / 3.5) 2160 * 8e6 - 0.2 * 75.2e9 + 0.04 * 65e9 = 4.24754e9 Pa,
  // p_e = 0.5 * 2160 * 8e6 + (1.63 * 2160 * 8e6 / 3.5 - 0.2 * 75.2e9 exp(-1.25)) exp(-0.3125)
  //     = 1.13752e10 Pa,
  // p = ((e - E_iv) p_e + (E_cv - e) p_c) / (E_cv - E_iv) with weights 5 / 10.9 and 5.9 / 10.9.
  const double p_c = (0.5 + 1.63 / 3.5) * 2160.0 * 8e6 - 0.2 * 75.2e9 + 0.04 * 65e9;
  const double p_e =
      0.5 * 2160.0 * 8e6 + (1.63 * 2160.0 * 8e6 / 3.5 - 0.2 * 75.2e9 * std::exp(-5.0 * 0.25)) *
                               std::exp(-5.0 * 0.25 * 0.25);
  EXPECT_NEAR(p_c, 4.247542857e9, 1e1);
  EXPECT_NEAR(p_e, 1.137515287e10, 1e2);
  const double expected = (5.0 * p_e + 5.9 * p_c) / 10.9;
  EXPECT_EQ(eos.region(2160.0, 8e6), Region::partly_vaporized);
  EXPECT_NEAR(eos.evaluate(2160.0, 8e6).p, expected, 1e-12 * expected);
  EXPECT_NEAR(expected, 7.517088733e9, 1e2);
}

TEST(TillotsonEos, PressureIsContinuousWhereTheFormsMeet) {
  const TillotsonEos eos(aluminium());
  const double tiny = 1e-9;
  for (const double rho : {0.3 * 2700.0, 0.6 * 2700.0, 0.8 * 2700.0, 0.99 * 2700.0}) {
    SCOPED_TRACE(rho);
    // At E_iv: the cold form below, the interpolation above.
    const double E_iv = 3.0e6;
    const double below_iv = eos.evaluate(rho, E_iv * (1.0 - tiny)).p;
    const double above_iv = eos.evaluate(rho, E_iv * (1.0 + tiny)).p;
    EXPECT_EQ(eos.region(rho, E_iv * (1.0 + tiny)), Region::partly_vaporized);
    EXPECT_NEAR(below_iv, above_iv, 1e-6 * std::abs(below_iv) + 1.0);
    // At E_cv: the interpolation below, the hot form above.
    const double E_cv = 13.9e6;
    const double below_cv = eos.evaluate(rho, E_cv * (1.0 - tiny)).p;
    const double above_cv = eos.evaluate(rho, E_cv * (1.0 + tiny)).p;
    EXPECT_EQ(eos.region(rho, E_cv * (1.0 - tiny)), Region::partly_vaporized);
    EXPECT_EQ(eos.region(rho, E_cv * (1.0 + tiny)), Region::hot_expanded);
    EXPECT_NEAR(below_cv, above_cv, 1e-6 * std::abs(below_cv) + 1.0);
  }
  // At rho0 in the hot and partly vaporized energies: expanded just below, compressed at rho0.
  for (const double e : {5e6, 20e6}) {
    const double at = eos.evaluate(2700.0, e).p;
    const double below = eos.evaluate(2700.0 * (1.0 - tiny), e).p;
    EXPECT_NE(eos.region(2700.0 * (1.0 - tiny), e), Region::compressed_or_cold);
    EXPECT_NEAR(at, below, 1e-6 * at) << "e = " << e;
  }
}

TEST(TillotsonEos, SoundSpeedIsTheIsentropicDerivativeInEveryRegion) {
  const TillotsonEos eos(aluminium());
  struct Case {
    double rho, e;
    Region region;
  };
  const Case cases[] = {
      {1.2 * 2700.0, 1e6, Region::compressed_or_cold},
      {1.5 * 2700.0, 5e6, Region::compressed_or_cold},
      {0.9 * 2700.0, 1e6, Region::compressed_or_cold},
      {0.7 * 2700.0, 2e6, Region::compressed_or_cold},
      {0.8 * 2700.0, 8e6, Region::partly_vaporized},
      {0.95 * 2700.0, 5e6, Region::partly_vaporized},
      {0.6 * 2700.0, 10e6, Region::partly_vaporized},
      {0.5 * 2700.0, 20e6, Region::hot_expanded},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(::testing::Message() << "rho = " << k.rho << ", e = " << k.e);
    ASSERT_EQ(eos.region(k.rho, k.e), k.region);
    const auto state = eos.evaluate(k.rho, k.e);
    const double c2_expected = isentropic_dp_drho(eos, k.rho, k.e);
    // Away from the floors, so that c is the derivative itself.
    ASSERT_GT(c2_expected, 1.01 * 1.5 * std::max(state.p, 0.0) / k.rho);
    ASSERT_GT(c2_expected, 1e-4 * 75.2e9 / 2700.0);
    EXPECT_NEAR(state.c * state.c, c2_expected, 1e-6 * c2_expected);
    EXPECT_NEAR(eos.unfloored_sound_speed_squared(k.rho, k.e), c2_expected, 1e-6 * c2_expected);
  }
  // The compressed value by hand at rho = 1.2 rho0, e = 1e6 (x = 1 / 7.2):
  // dp/drho = a e + b e (1 + 3x) / (x + 1)^2 + (A + 2 B mu) / rho0 = 3.97618e7 m^2/s^2,
  // dp/de = a rho + b rho / (x + 1)^2, c^2 = dp/drho + p / rho^2 dp/de = 5.27185e7 m^2/s^2.
  const double x = 1.0 / 7.2;
  const double dp_drho = 0.5e6 + 1.63e6 * (1.0 + 3.0 * x) / ((x + 1.0) * (x + 1.0)) +
                         (75.2e9 + 2.0 * 65e9 * 0.2) / 2700.0;
  const double dp_de = 0.5 * 3240.0 + 1.63 * 3240.0 / ((x + 1.0) * (x + 1.0));
  const double p = eos.evaluate(3240.0, 1e6).p;
  const double c2 = dp_drho + p / (3240.0 * 3240.0) * dp_de;
  EXPECT_NEAR(dp_drho, 3.97617789e7, 1.0);
  EXPECT_NEAR(eos.evaluate(3240.0, 1e6).c, std::sqrt(c2), 1e-9 * std::sqrt(c2));
  EXPECT_NEAR(c2, 5.2718464e7, 1e1);
}

TEST(TillotsonEos, SoundSpeedIsFlooredInDeepTension) {
  const TillotsonEos eos(aluminium());
  // rho = 0.3 rho0, e = 0: p = -0.7 A + 0.49 B = -2.079e10 Pa and
  // c^2 = (A + 2 B mu) / rho0 + p / rho^2 (a + b) rho = -6.05e7 < 0: no real sound speed; c is
  // floored at 1 % of sqrt(A / rho0) = 52.775 m/s.
  const double rho = 0.3 * 2700.0;
  EXPECT_NEAR(eos.evaluate(rho, 0.0).p, -0.7 * 75.2e9 + 0.49 * 65e9, 1e-3);
  const double c2 = (75.2e9 - 2.0 * 65e9 * 0.7) / 2700.0 +
                    (-0.7 * 75.2e9 + 0.49 * 65e9) / (rho * rho) * 2.13 * rho;
  EXPECT_LT(c2, 0.0);
  EXPECT_NEAR(eos.unfloored_sound_speed_squared(rho, 0.0), c2, 1e-9 * std::abs(c2));
  EXPECT_NEAR(eos.evaluate(rho, 0.0).c, 0.01 * std::sqrt(75.2e9 / 2700.0), 1e-9);
  EXPECT_NEAR(eos.evaluate(rho, 0.0).c, 52.775, 1e-3);
}

TEST(TillotsonEos, SoundSpeedHasTheIdealGasFloorWhereTheExpandedFormIsUnstable) {
  // Water as in miluphcuda material_data/Water.cfg (Woolfson 2007): rho0 1000, A 20 GPa, B 10 GPa,
  // E0 2 MJ/kg, E_iv 0.4 MJ/kg, E_cv 2 MJ/kg, a 0.5, b 0.9, alpha = beta = 5. At rho = 750,
  // e = 3 MJ/kg (hot expanded) dp/drho|_s < 0; c is then sqrt((a + 1) p / rho).
  TillotsonParameters water;
  water.reference_density = 1000.0;
  water.A = 2.0e10;
  water.B = 1.0e10;
  water.E0 = 2.0e6;
  water.E_iv = 4.0e5;
  water.E_cv = 2.0e6;
  water.a = 0.5;
  water.b = 0.9;
  water.alpha = 5.0;
  water.beta = 5.0;
  const TillotsonEos eos(water);
  ASSERT_EQ(eos.region(750.0, 3e6), Region::hot_expanded);
  const double c2 = isentropic_dp_drho(eos, 750.0, 3e6);
  EXPECT_LT(c2, 0.0);
  EXPECT_NEAR(eos.unfloored_sound_speed_squared(750.0, 3e6), c2, 1e-6 * std::abs(c2));
  const auto state = eos.evaluate(750.0, 3e6);
  EXPECT_GT(state.p, 0.0);
  EXPECT_NEAR(state.c, std::sqrt(1.5 * state.p / 750.0), 1e-9 * state.c);
  EXPECT_NEAR(state.c, 1341.66, 0.01);  // p = 9.0003e8 Pa
}

TEST(TillotsonEos, FarExpandedVapourIsTheIdealGas) {
  // rho = 0.01 rho0: z = 99, exp(-alpha z^2) underflows to 0 and p = a rho e, the ideal gas with
  // gamma = a + 1; c^2 = a e + a^2 e = (a + 1) p / rho.
  const TillotsonEos eos(aluminium());
  const double rho = 27.0;
  const double e = 50e6;
  const auto state = eos.evaluate(rho, e);
  EXPECT_NEAR(state.p, 0.5 * rho * e, 1e-12 * state.p);
  EXPECT_NEAR(state.c * state.c, 1.5 * state.p / rho, 1e-9 * state.c * state.c);
}

TEST(TillotsonEos, NegativeEnergyIsEvaluatedAtZero) {
  const TillotsonEos eos(aluminium());
  const auto negative = eos.evaluate(2600.0, -1e3);
  const auto zero = eos.evaluate(2600.0, 0.0);
  EXPECT_EQ(negative.p, zero.p);
  EXPECT_EQ(negative.c, zero.c);
}

TEST(TillotsonEos, EnergyForPressureRoundTrips) {
  const TillotsonEos eos(aluminium());
  struct Case {
    double rho, p;
  };
  // Compression, cold expansion, the partly vaporized and the hot region.
  for (const Case k : {Case{3240.0, 3e10}, Case{2700.0, 1e9}, Case{2430.0, -1e9},
                       Case{2160.0, 7.5e9}, Case{1350.0, 1.5e10}}) {
    SCOPED_TRACE(::testing::Message() << "rho = " << k.rho << ", p = " << k.p);
    const double e = eos.specific_energy_for_pressure(k.rho, k.p);
    EXPECT_GE(e, 0.0);
    EXPECT_NEAR(eos.evaluate(k.rho, e).p, k.p, 1e-9 * std::abs(k.p));
  }
  EXPECT_EQ(eos.specific_energy_for_pressure(2700.0, 0.0), 0.0);
  // Below the cold pressure p(rho, 0) an e < 0 would be needed.
  EXPECT_THROW(eos.specific_energy_for_pressure(2700.0, -1e8), std::invalid_argument);
}

TEST(TillotsonEos, RejectsInvalidParameters) {
  auto q = aluminium();
  q.reference_density = 0.0;
  EXPECT_THROW(TillotsonEos{q}, std::invalid_argument);
  q = aluminium();
  q.A = 0.0;
  EXPECT_THROW(TillotsonEos{q}, std::invalid_argument);
  q = aluminium();
  q.E0 = -1.0;
  EXPECT_THROW(TillotsonEos{q}, std::invalid_argument);
  q = aluminium();
  q.E_cv = q.E_iv;
  EXPECT_THROW(TillotsonEos{q}, std::invalid_argument);
  q = aluminium();
  q.alpha = -5.0;
  EXPECT_THROW(TillotsonEos{q}, std::invalid_argument);
  EXPECT_NO_THROW(TillotsonEos{aluminium()});
}

}  // namespace
}  // namespace shard
