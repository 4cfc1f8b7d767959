// Linear, polynomial and Mie-Grueneisen EOS against values computed by hand from their formulas,
// the isentropic sound speed against finite differences, and the Mie-Grueneisen Hugoniot.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "shard/materials/linear_eos.hpp"
#include "shard/materials/mie_gruneisen_eos.hpp"
#include "shard/materials/polynomial_eos.hpp"

namespace shard {
namespace {

// c^2 must equal dp/drho|_s = dp/drho|_e + p / rho^2 dp/de; the two partial derivatives here are
// central differences of evaluate().p.
void expect_isentropic_sound_speed(const EquationOfState& eos, double rho, double e) {
  const double h_rho = 1e-6 * rho;
  const double h_e = 1e-6 * std::max(std::abs(e), 1e3);
  const double dp_drho =
      (eos.evaluate(rho + h_rho, e).p - eos.evaluate(rho - h_rho, e).p) / (2.0 * h_rho);
  const double dp_de = (eos.evaluate(rho, e + h_e).p - eos.evaluate(rho, e - h_e).p) / (2.0 * h_e);
  const auto state = eos.evaluate(rho, e);
  const double c2_expected = dp_drho + state.p / (rho * rho) * dp_de;
  ASSERT_GT(c2_expected, 0.0);
  EXPECT_NEAR(state.c * state.c, c2_expected, 1e-6 * c2_expected)
      << eos.name() << " at rho = " << rho << ", e = " << e;
}

// Rubber of the colliding rings (docs/validation.md, case C3): rho0 = 1010, c0 = 852, K = rho0
// c0^2.
LinearEosParameters rubber() {
  return {1010.0, 1010.0 * 852.0 * 852.0};
}

TEST(LinearEos, PressureIsBulkModulusTimesCompression) {
  const LinearEos eos(rubber());
  // K = 1010 * 852^2 = 733 163 040 Pa; at rho = 1020, mu = 10/1010 and p = K mu = 852^2 * 10.
  const auto state = eos.evaluate(1020.0, 12345.0);
  EXPECT_NEAR(state.p, 852.0 * 852.0 * 10.0, 1e-6);  // 7 259 040 Pa, independent of e
  EXPECT_NEAR(state.c, 852.0, 1e-12);                // c = sqrt(K / rho0) = c0
  const auto tension = eos.evaluate(1000.0, 0.0);
  EXPECT_NEAR(tension.p, -852.0 * 852.0 * 10.0, 1e-6);
}

TEST(LinearEos, ZeroPressureAtReferenceDensity) {
  const LinearEos eos(rubber());
  EXPECT_EQ(eos.evaluate(1010.0, 0.0).p, 0.0);
}

TEST(LinearEos, SoundSpeedIsTheIsentropicDerivative) {
  const LinearEos eos(rubber());
  expect_isentropic_sound_speed(eos, 1030.0, 0.0);
  expect_isentropic_sound_speed(eos, 990.0, 5e3);
}

TEST(LinearEos, EnergyForPressureOnlyWhereTheDensityGivesIt) {
  const LinearEos eos(rubber());
  EXPECT_EQ(eos.specific_energy_for_pressure(1010.0, 0.0), 0.0);
  EXPECT_THROW(eos.specific_energy_for_pressure(1010.0, 1e5), std::invalid_argument);
}

TEST(LinearEos, RejectsNonPositiveParameters) {
  EXPECT_THROW(LinearEos({0.0, 1e9}), std::invalid_argument);
  EXPECT_THROW(LinearEos({1000.0, -1.0}), std::invalid_argument);
}

PolynomialEosParameters polynomial_example() {
  return {1000.0, 1e5, 2e9, 3e9, 4e9, 0.5, 0.6, 0.7};
}

TEST(PolynomialEos, PressureInCompressionFromAllTerms) {
  const PolynomialEos eos(polynomial_example());
  // rho = 1100: mu = 0.1; e = 2e5 J/kg: rho0 e = 2e8 J/m^3.
  // p = 1e5 + 2e9*0.1 + 3e9*0.01 + 4e9*0.001 + (0.5 + 0.6*0.1 + 0.7*0.01) * 2e8
  //   = 1e5 + 2e8 + 3e7 + 4e6 + 1.134e8 = 3.475e8 Pa
  const double expected = 1e5 + 2e9 * 0.1 + 3e9 * 0.01 + 4e9 * 0.001 + (0.5 + 0.06 + 0.007) * 2e8;
  EXPECT_NEAR(eos.evaluate(1100.0, 2e5).p, expected, 1e-9 * expected);
  EXPECT_NEAR(expected, 3.475e8, 1.0);
}

TEST(PolynomialEos, TensionDropsTheQuadraticTerms) {
  const PolynomialEos eos(polynomial_example());
  // rho = 900: mu = -0.1; C2 mu^2 and C6 mu^2 are dropped (LS-DYNA):
  // p = 1e5 + 2e9*(-0.1) + 4e9*(-0.001) + (0.5 - 0.06) * 2e8 = 1e5 - 2e8 - 4e6 + 8.8e7 = -1.159e8
  const double expected = 1e5 - 2e8 - 4e6 + 0.44 * 2e8;
  EXPECT_NEAR(eos.evaluate(900.0, 2e5).p, expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(expected, -1.159e8, 1.0);
}

TEST(PolynomialEos, ZeroPressureAtReferenceDensityWithoutC0) {
  auto q = polynomial_example();
  q.C0 = 0.0;
  const PolynomialEos eos(q);
  EXPECT_EQ(eos.evaluate(1000.0, 0.0).p, 0.0);
  // c^2 = dp/drho|_e = C1 / rho0 at the reference state.
  EXPECT_NEAR(eos.evaluate(1000.0, 0.0).c, std::sqrt(2e9 / 1000.0), 1e-9);
}

TEST(PolynomialEos, SoundSpeedIsTheIsentropicDerivative) {
  const PolynomialEos eos(polynomial_example());
  expect_isentropic_sound_speed(eos, 1100.0, 2e5);
  expect_isentropic_sound_speed(eos, 1300.0, 1e6);
  expect_isentropic_sound_speed(eos, 950.0, 1e5);
}

TEST(PolynomialEos, IdealGasAsASpecialCase) {
  // C4 = C5 = gamma - 1 = 0.4: p = 0.4 (1 + mu) rho0 e = 0.4 rho e.
  const PolynomialEos eos({1.0, 0.0, 0.0, 0.0, 0.0, 0.4, 0.4, 0.0});
  EXPECT_NEAR(eos.evaluate(1.0, 2.5).p, 1.0, 1e-14);             // 0.4 * 1 * 2.5
  EXPECT_NEAR(eos.evaluate(0.5, 2.5).p, 0.5, 1e-14);             // 0.4 * 0.5 * 2.5
  EXPECT_NEAR(eos.evaluate(1.0, 2.5).c, std::sqrt(1.4), 1e-12);  // sqrt(gamma p / rho)
}

TEST(PolynomialEos, EnergyForPressureRoundTrips) {
  const PolynomialEos eos(polynomial_example());
  const double e = eos.specific_energy_for_pressure(1100.0, 5e8);
  EXPECT_NEAR(eos.evaluate(1100.0, e).p, 5e8, 1e-6);
  EXPECT_THROW(PolynomialEos({1000.0, 0.0, 1e9}).specific_energy_for_pressure(1000.0, 1.0),
               std::invalid_argument);
}

// OFHC copper as in case D2 of docs/validation.md (Uintah MaterialData): rho0 8960, c0 3940,
// s 1.489, Gamma0 2.02.
MieGruneisenParameters copper() {
  return {8960.0, 3940.0, 1.489, 2.02};
}

TEST(MieGruneisenEos, PressureInCompression) {
  const MieGruneisenEos eos(copper());
  // rho = 1.2 rho0: mu = 0.2, D = 1 - 0.489 * 0.2 = 0.9022; e = 1e5 J/kg:
  // p = rho0 c0^2 mu (1 + (1 - 2.02/2) mu) / D^2 + Gamma0 rho0 e = 3.59178e10 Pa
  const double D = 1.0 - 0.489 * 0.2;
  const double expected =
      8960.0 * 3940.0 * 3940.0 * 0.2 * (1.0 - 0.01 * 0.2) / (D * D) + 2.02 * 8960.0 * 1e5;
  EXPECT_NEAR(eos.evaluate(1.2 * 8960.0, 1e5).p, expected, 1e-12 * expected);
  EXPECT_NEAR(expected, 3.59178e10, 1e6);
}

TEST(MieGruneisenEos, PressureInTensionIsLinear) {
  const MieGruneisenEos eos(copper());
  // rho = 0.95 rho0: mu = -0.05; e = 1e4: p = rho0 c0^2 (-0.05) + Gamma0 rho0 e = -6.77358e9 Pa
  const double expected = 8960.0 * 3940.0 * 3940.0 * -0.05 + 2.02 * 8960.0 * 1e4;
  EXPECT_NEAR(eos.evaluate(0.95 * 8960.0, 1e4).p, expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(expected, -6.7735808e9, 1.0);
}

TEST(MieGruneisenEos, ZeroPressureAndBulkSoundSpeedAtReference) {
  const MieGruneisenEos eos(copper());
  const auto state = eos.evaluate(8960.0, 0.0);
  EXPECT_EQ(state.p, 0.0);
  EXPECT_NEAR(state.c, 3940.0, 1e-9);
}

TEST(MieGruneisenEos, PressureOnTheHugoniotIsTheHugoniotPressure) {
  const MieGruneisenEos eos(copper());
  const double rho0 = 8960.0;
  for (const double mu : {1e-3, 0.05, 0.2, 0.5, 1.0}) {
    const double rho = rho0 * (1.0 + mu);
    const double D = 1.0 - (1.489 - 1.0) * mu;
    const double p_H = rho0 * 3940.0 * 3940.0 * mu * (1.0 + mu) / (D * D);
    // The same curve in Meyers' variable eta = 1 - rho0 / rho: p_H = rho0 c0^2 eta / (1 - s eta)^2.
    const double eta = 1.0 - rho0 / rho;
    EXPECT_NEAR(p_H, rho0 * 3940.0 * 3940.0 * eta / std::pow(1.0 - 1.489 * eta, 2), 1e-12 * p_H);
    const double e_H = 0.5 * p_H * (1.0 / rho0 - 1.0 / rho);
    EXPECT_NEAR(eos.hugoniot_pressure(rho), p_H, 1e-12 * p_H) << "mu = " << mu;
    EXPECT_NEAR(eos.hugoniot_energy(rho), e_H, 1e-12 * e_H) << "mu = " << mu;
    EXPECT_NEAR(eos.evaluate(rho, e_H).p, p_H, 1e-12 * p_H) << "mu = " << mu;
  }
  // mu = 0.2: p_H = 8960 * 3940^2 * 0.2 * 1.2 / 0.9022^2 = 4.10115e10 Pa
  EXPECT_NEAR(eos.hugoniot_pressure(1.2 * rho0), 4.10115e10, 1e6);
}

TEST(MieGruneisenEos, HugoniotGivesTheLinearShockVelocity) {
  // Rankine-Hugoniot from rest: p_H = rho0 Us up and rho0 Us = rho (Us - up); with Us = c0 + s up.
  const MieGruneisenEos eos(copper());
  const double rho0 = 8960.0;
  const double up = 500.0;
  const double Us = 3940.0 + 1.489 * up;
  const double rho = rho0 * Us / (Us - up);
  EXPECT_NEAR(eos.hugoniot_pressure(rho), rho0 * Us * up, 1e-10 * rho0 * Us * up);
}

TEST(MieGruneisenEos, SoundSpeedIsTheIsentropicDerivative) {
  const MieGruneisenEos eos(copper());
  expect_isentropic_sound_speed(eos, 1.2 * 8960.0, 1e5);
  expect_isentropic_sound_speed(eos, 1.6 * 8960.0, 1e6);
  expect_isentropic_sound_speed(eos, 1.01 * 8960.0, 0.0);
  expect_isentropic_sound_speed(eos, 0.95 * 8960.0, 1e4);
}

TEST(MieGruneisenEos, EnergyForPressureRoundTrips) {
  const MieGruneisenEos eos(copper());
  for (const double rho : {0.9 * 8960.0, 8960.0, 1.3 * 8960.0}) {
    const double e = eos.specific_energy_for_pressure(rho, 1e9);
    EXPECT_NEAR(eos.evaluate(rho, e).p, 1e9, 1e-3);
  }
}

TEST(MieGruneisenEos, ThrowsBeyondTheLimitingCompression) {
  const MieGruneisenEos eos(copper());
  // rho / rho0 = s / (s - 1) = 1.489 / 0.489 = 3.045
  EXPECT_THROW(eos.evaluate(3.1 * 8960.0, 0.0), std::domain_error);
  EXPECT_NO_THROW(eos.evaluate(3.0 * 8960.0, 0.0));
}

TEST(MieGruneisenEos, RejectsInvalidParameters) {
  EXPECT_THROW(MieGruneisenEos({8960.0, 0.0, 1.5, 2.0}), std::invalid_argument);
  EXPECT_THROW(MieGruneisenEos({-1.0, 3940.0, 1.5, 2.0}), std::invalid_argument);
  EXPECT_THROW(MieGruneisenEos({8960.0, 3940.0, 1.5, -2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace shard
