// The JWL EOS against values computed by hand, its ideal-gas limit at large expansion, the sound
// speed against finite differences along an isentrope, the inverse for a body's initial pressure,
// and the Chapman-Jouguet state of the TNT and Comp B parameters against their handbook values.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "shard/materials/jwl_eos.hpp"
#include "support/isentrope.hpp"

namespace shard {
namespace {

// TNT as docs/validation.md lists it (blastFoam), with E0 = 7.0 GJ/m^3 (blastFoam
// KingeryBulmash_wedge).
JwlParameters tnt() {
  return {1630.0, 371.21e9, 3.23e9, 4.15, 0.95, 0.30, 7.0e9};
}

// Comp B as case F5 of docs/validation.md lists it (Uintah JWLEOSCompBProd), with E0 = 8.5 GJ/m^3
// (Dobratz & Crawford 1985).
JwlParameters comp_b() {
  return {1717.0, 502.95e9, 3.996e9, 4.062, 0.948, 0.35, 8.5e9};
}

double by_hand(const JwlParameters& q, double rho, double e) {
  const double V = q.reference_density / rho;
  return q.A * (1.0 - q.omega / (q.R1 * V)) * std::exp(-q.R1 * V) +
         q.B * (1.0 - q.omega / (q.R2 * V)) * std::exp(-q.R2 * V) + q.omega * rho * e;
}

using testing::isentropic_dp_drho;

TEST(JwlEos, PressureAtHandComputedStates) {
  const JwlEos eos(tnt());
  // V = 1, e = E0 / rho0 = 4.29448e6 J/kg (the products at the explosive's density and energy):
  // p = 371.21e9 (1 - 0.3 / 4.15) exp(-4.15) + 3.23e9 (1 - 0.3 / 0.95) exp(-0.95) + 0.3 * 7e9
  //   = 5.42888e9 + 0.85470e9 + 2.1e9 = 8.38358e9 Pa
  const double e0 = 7.0e9 / 1630.0;
  const double at_v1 = 371.21e9 * (1.0 - 0.3 / 4.15) * std::exp(-4.15) +
                       3.23e9 * (1.0 - 0.3 / 0.95) * std::exp(-0.95) + 0.3 * 7.0e9;
  EXPECT_NEAR(eos.initial_specific_energy(), e0, 1e-9);
  EXPECT_NEAR(eos.evaluate(1630.0, e0).p, at_v1, 1e-12 * at_v1);
  EXPECT_NEAR(at_v1, 8.383577136e9, 1e1);
  // V = 0.5 (rho = 3260), e = 2e6: 4.25654e10 Pa; V = 2 (rho = 815), e = 3e6: 1.22924e9 Pa.
  EXPECT_NEAR(eos.evaluate(3260.0, 2e6).p, by_hand(tnt(), 3260.0, 2e6), 1e-12 * 4.3e10);
  EXPECT_NEAR(by_hand(tnt(), 3260.0, 2e6), 4.256536735e10, 1e2);
  EXPECT_NEAR(eos.evaluate(815.0, 3e6).p, by_hand(tnt(), 815.0, 3e6), 1e-12 * 1.2e9);
  EXPECT_NEAR(by_hand(tnt(), 815.0, 3e6), 1.229244169e9, 1e1);
}

TEST(JwlEos, LargeExpansionIsTheIdealGas) {
  const JwlEos eos(tnt());
  // V = 50: exp(-4.15 * 50) ~ 1e-90 and B exp(-0.95 * 50) ~ 1e-11 Pa; p -> omega rho e and
  // c^2 -> (1 + omega) p / rho, the ideal gas with gamma = 1 + omega.
  const double rho = 1630.0 / 50.0;
  const auto state = eos.evaluate(rho, 1e6);
  EXPECT_NEAR(state.p, 0.3 * rho * 1e6, 1e-12 * state.p);  // 9.78e6 Pa
  EXPECT_NEAR(state.c * state.c, 1.3 * state.p / rho, 1e-9 * state.c * state.c);
  // The exponential terms fall off with V: at V = 7 they are still 0.8 % of p.
  const double rho7 = 1630.0 / 7.0;
  const double gas7 = 0.3 * rho7 * 1e6;
  EXPECT_GT(std::abs(eos.evaluate(rho7, 1e6).p - gas7), 1e-3 * gas7);
}

TEST(JwlEos, SoundSpeedIsTheIsentropicDerivative) {
  for (const JwlParameters& q : {tnt(), comp_b()}) {
    const JwlEos eos(q);
    for (const double V : {0.5, 0.75, 1.0, 2.0, 7.0}) {
      for (const double e : {1e6, 4e6}) {
        SCOPED_TRACE(::testing::Message()
                     << "rho0 = " << q.reference_density << ", V = " << V << ", e = " << e);
        const double rho = q.reference_density / V;
        const double c2 = isentropic_dp_drho(eos, rho, e);
        ASSERT_GT(c2, 0.0);
        const double c = eos.evaluate(rho, e).c;
        EXPECT_NEAR(c * c, c2, 1e-6 * c2);
      }
    }
  }
  // By hand at V = 1, e = E0 / rho0 for TNT: dp/drho = omega e - (1 / rho0) sum A_i exp(-R_i)
  // (omega / R_i + omega - R_i), c^2 = dp/drho + omega p / rho = 1.66499e7 m^2/s^2.
  const double e0 = 7.0e9 / 1630.0;
  const double dp_drho = 0.3 * e0 - (371.21e9 * std::exp(-4.15) * (0.3 / 4.15 + 0.3 - 4.15) +
                                     3.23e9 * std::exp(-0.95) * (0.3 / 0.95 + 0.3 - 0.95)) /
                                        1630.0;
  const double p = by_hand(tnt(), 1630.0, e0);
  const double c2 = dp_drho + 0.3 * p / 1630.0;
  EXPECT_NEAR(JwlEos(tnt()).evaluate(1630.0, e0).c, std::sqrt(c2), 1e-9 * std::sqrt(c2));
  EXPECT_NEAR(c2, 1.66499e7, 1e2);
}

TEST(JwlEos, EnergyForPressureRoundTrips) {
  const JwlEos eos(comp_b());
  for (const double rho : {0.5 * 1717.0, 1717.0, 1.3 * 1717.0}) {
    for (const double p : {1e8, 1e9, 2e10}) {
      const double e = eos.specific_energy_for_pressure(rho, p);
      EXPECT_NEAR(eos.evaluate(rho, e).p, p, 1e-9 * p) << "rho = " << rho << ", p = " << p;
    }
  }
  // By hand at V = 1: e = (p - p(rho0, 0)) / (omega rho0).
  const double p0 = by_hand(comp_b(), 1717.0, 0.0);
  EXPECT_NEAR(eos.specific_energy_for_pressure(1717.0, 2e10), (2e10 - p0) / (0.35 * 1717.0), 1e-6);
}

// Dobratz & Crawford, LLNL Explosives Handbook (1985): TNT at 1.630 g/cm^3 detonates at
// D = 6.93 km/s with P_CJ = 0.21 Mbar. The quoted digits bound the JWL fit's CJ state to
// +-5 m/s and +-0.5 GPa (half a unit in the last digit).
TEST(JwlEos, ChapmanJouguetStateOfTntIsTheHandbooks) {
  const ChapmanJouguetState cj = JwlEos(tnt()).chapman_jouguet_state();
  EXPECT_NEAR(cj.velocity, 6930.0, 5.0);    // 6929.4 m/s
  EXPECT_NEAR(cj.pressure, 21.0e9, 0.5e9);  // 21.00 GPa
  EXPECT_NEAR(cj.relative_volume, 0.7317, 1e-3);
}

// Comp B grade A at 1.717 g/cm^3 (Dobratz & Crawford 1985): D = 7.98 km/s, P_CJ = 29.5 GPa.
// The Uintah parameters of case F5 (docs/validation.md) are another fit than the handbook's; with
// the handbook's E0 their CJ state is 8026 m/s and 29.83 GPa, 0.6 % and 1.1 % above it. The bounds
// (1 % and 2 %) are those two fits' spread, not the digits of the handbook.
TEST(JwlEos, ChapmanJouguetStateOfCompBIsCloseToTheHandbooks) {
  const ChapmanJouguetState cj = JwlEos(comp_b()).chapman_jouguet_state();
  EXPECT_NEAR(cj.velocity, 7980.0, 0.01 * 7980.0);
  EXPECT_NEAR(cj.pressure, 29.5e9, 0.02 * 29.5e9);
}

TEST(JwlEos, ChapmanJouguetStateIsOnTheHugoniotAndSonic) {
  for (const JwlParameters& q : {tnt(), comp_b()}) {
    SCOPED_TRACE(q.reference_density);
    const JwlEos eos(q);
    const ChapmanJouguetState cj = eos.chapman_jouguet_state();
    const double rho0 = q.reference_density;
    const double V = cj.relative_volume;
    EXPECT_NEAR(cj.density, rho0 / V, 1e-9 * cj.density);
    // On the products' Hugoniot e - E0 / rho0 = p (1/rho0 - 1/rho) / 2 ...
    EXPECT_NEAR(cj.specific_energy - q.E0 / rho0, 0.5 * cj.pressure * (1.0 - V) / rho0,
                1e-9 * cj.specific_energy);
    // ... and given by the EOS ...
    const auto state = eos.evaluate(cj.density, cj.specific_energy);
    EXPECT_NEAR(state.p, cj.pressure, 1e-9 * cj.pressure);
    // ... where the flow behind the front is sonic: with the Rayleigh line D^2 = p / (rho0 (1 - V))
    // and u = D (1 - V), c = D - u = D V.
    EXPECT_NEAR(state.c, cj.velocity * V, 1e-5 * state.c);
  }
}

TEST(JwlEos, ChapmanJouguetStateNeedsADetonationEnergy) {
  auto q = tnt();
  q.E0 = 0.0;
  EXPECT_THROW(JwlEos(q).chapman_jouguet_state(), std::domain_error);
}

TEST(JwlEos, RejectsInvalidParameters) {
  auto q = tnt();
  q.reference_density = 0.0;
  EXPECT_THROW(JwlEos{q}, std::invalid_argument);
  q = tnt();
  q.omega = 0.0;
  EXPECT_THROW(JwlEos{q}, std::invalid_argument);
  q = tnt();
  q.R2 = -1.0;
  EXPECT_THROW(JwlEos{q}, std::invalid_argument);
  q = tnt();
  q.E0 = -1.0;
  EXPECT_THROW(JwlEos{q}, std::invalid_argument);
  EXPECT_NO_THROW(JwlEos{tnt()});
}

}  // namespace
}  // namespace shard
