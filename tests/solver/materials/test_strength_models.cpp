// Strength models, radial return and the Jaumann deviatoric stress update against values computed
// by hand from their formulas.

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "shard/materials/deviatoric_stress.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/hydrodynamic_strength.hpp"
#include "shard/materials/johnson_cook_strength.hpp"
#include "shard/materials/plastic_heating.hpp"
#include "shard/materials/radial_return.hpp"
#include "shard/materials/steinberg_guinan_strength.hpp"
#include "shard/materials/von_mises_strength.hpp"

namespace shard {
namespace {

// Copper of the bilinear Taylor bar (docs/validation.md, case D1): E = 117 GPa, nu = 0.35, so
// G = E / (2 (1 + nu)) = 117e9 / 2.7 = 43.333 GPa; Y0 = 0.4 GPa; H = 0.1 GPa.
constexpr double kG = 117e9 / 2.7;
constexpr double kY0 = 0.4e9;
constexpr double kH = 0.1e9;

VonMisesStrength taylor_bar_copper() {
  return VonMisesStrength({kG, kY0, kH});
}

// OFHC copper, Johnson-Cook (docs/validation.md, case D2, Uintah MaterialData): A = 90 MPa, B = 292
// MPa, n = 0.31, C = 0.025, m = 1.09, T_m = 1356 K, T_r = 298 K, G = 46 GPa.
JohnsonCookParameters ofhc_copper_jc() {
  return {46e9, 90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 298.0, 1356.0};
}

// OFHC copper, Steinberg-Guinan (Steinberg 1996 as in Uintah MaterialData SCG_CopperOFHC.xml):
// G0 = 47.7 GPa, Y0 = 0.12 GPa, Y_max = 0.64 GPa, beta = 36, n = 0.45, A = 2.83 /Mbar,
// B = 3.77e-4 /K, T_m0 = 1790 K, Gamma0 = 2.02, a = 1.5.
SteinbergGuinanParameters ofhc_copper_sg() {
  return {47.7e9, 0.12e9, 0.64e9, 36.0, 0.45, 0.0, 2.83e-11, 3.77e-4, 1790.0, 2.02, 1.5, 300.0};
}

StrengthState state_at(double eps_p, double rate = 0.0, double T = 298.0) {
  StrengthState s;
  s.equivalent_plastic_strain = eps_p;
  s.plastic_strain_rate = rate;
  s.temperature = T;
  s.density = 8930.0;
  return s;
}

TEST(VonMisesStress, IncludesTheOutOfPlaneComponents) {
  // 3D: S = diag(2, -1, -1) + shear 0.5 in xy: S:S = 4 + 1 + 1 + 2 * 0.25 = 6.5.
  Mat<3> S3 = Mat<3>::Zero();
  S3.diagonal() << 2.0, -1.0, -1.0;
  S3(0, 1) = S3(1, 0) = 0.5;
  EXPECT_NEAR(von_mises_stress<3>(S3), std::sqrt(1.5 * 6.5), 1e-14);
  // 2D plane strain: S_zz = -(S_xx + S_yy) = -1: the same deviator, the same sigma_eq.
  Mat<2> S2;
  S2 << 2.0, 0.5, 0.5, -1.0;
  EXPECT_NEAR(von_mises_stress<2>(S2), std::sqrt(1.5 * 6.5), 1e-14);
  // 1D uniaxial strain: S_yy = S_zz = -S_xx / 2, so sigma_eq = 3/2 |S_xx|.
  Mat<1> S1;
  S1 << 2.0;
  EXPECT_NEAR(von_mises_stress<1>(S1), 3.0, 1e-14);
}

// Uniaxial strain eps_xx(t) = eps_dot t in steps of d eps = 1e-5 up to eps = 0.01, through the
// Jaumann update and the radial return, in Dim dimensions (L = eps_dot e_x e_x).
template <int Dim>
void check_uniaxial_strain_path() {
  const auto model = taylor_bar_copper();
  const double eps_dot = 1e3;
  const double dt = 1e-8;
  const double d_eps = eps_dot * dt;
  Mat<Dim> L = Mat<Dim>::Zero();
  L(0, 0) = eps_dot;
  Mat<Dim> S = Mat<Dim>::Zero();
  StrengthState state = state_at(0.0);
  double eps_onset = -1.0;
  const int steps = 1000;
  double sigma_at_600 = 0.0;
  double eps_p_at_600 = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const auto r = update_deviatoric_stress<Dim>(S, L, dt, model, state);
    state.equivalent_plastic_strain += r.plastic_strain_increment;
    const double eps = k * d_eps;
    if (eps_onset < 0.0 && r.plastic_strain_increment > 0.0) eps_onset = eps;
    if (eps_onset < 0.0) {
      // Elastic: S_xx = 2 G e'_xx with e'_xx = eps - eps/3 = 2/3 eps (slope 2G for the deviatoric
      // part), and sigma_eq = 3/2 S_xx = 2 G eps.
      ASSERT_NEAR(S(0, 0), 2.0 * kG * (2.0 / 3.0) * eps, 1e-6 * kG * eps) << "step " << k;
      ASSERT_NEAR(von_mises_stress<Dim>(S), 2.0 * kG * eps, 1e-6 * kG * eps);
    } else {
      // On the yield surface: sigma_eq = Y0 + H eps_p.
      ASSERT_NEAR(von_mises_stress<Dim>(S), kY0 + kH * state.equivalent_plastic_strain, 1.0);
    }
    if (k == 600) {
      sigma_at_600 = von_mises_stress<Dim>(S);
      eps_p_at_600 = state.equivalent_plastic_strain;
    }
  }
  // Yield onset where 2 G eps = Y0: eps_y = 0.4e9 / (2 * 43.333e9) = 4.6154e-3, i.e. within the
  // step that crosses it.
  const double eps_y = kY0 / (2.0 * kG);
  EXPECT_NEAR(eps_y, 4.6154e-3, 1e-7);
  EXPECT_GT(eps_onset, eps_y);
  EXPECT_LE(eps_onset, eps_y + d_eps);
  // Hardening: in equivalent stress against the equivalent total (deviatoric) strain
  // e_eq = 2/3 eps, the slope is 3 G H / (3 G + H) = 3 * 43.333e9 * 0.1e9 / 130.1e9 = 9.9923e7 Pa;
  // against the plastic strain it is H.
  const double sigma_end = von_mises_stress<Dim>(S);
  const double de_eq = (2.0 / 3.0) * (steps - 600) * d_eps;
  const double slope = 3.0 * kG * kH / (3.0 * kG + kH);
  EXPECT_NEAR(slope, 9.9923e7, 1e3);
  EXPECT_NEAR((sigma_end - sigma_at_600) / de_eq, slope, 1e-6 * slope);
  EXPECT_NEAR((sigma_end - sigma_at_600) / (state.equivalent_plastic_strain - eps_p_at_600), kH,
              1e-6 * kH);
  // Plastic strain at eps = 0.01: eps_p = (2 G eps - Y0) / (3 G + H) = 0.46667e9 / 130.1e9.
  const double eps_p_expected = (2.0 * kG * 0.01 - kY0) / (3.0 * kG + kH);
  EXPECT_NEAR(eps_p_expected, 3.5870e-3, 1e-7);
  EXPECT_NEAR(state.equivalent_plastic_strain, eps_p_expected, 1e-9);
}

TEST(UniaxialStrain, ElasticSlopeYieldOnsetAndHardeningIn1D) {
  check_uniaxial_strain_path<1>();
}
TEST(UniaxialStrain, ElasticSlopeYieldOnsetAndHardeningIn2D) {
  check_uniaxial_strain_path<2>();
}
TEST(UniaxialStrain, ElasticSlopeYieldOnsetAndHardeningIn3D) {
  check_uniaxial_strain_path<3>();
}

TEST(RadialReturn, LinearHardeningHasTheConsistentIncrement) {
  const auto model = taylor_bar_copper();
  // eps_p = 0.1: Y = 0.4e9 + 0.1e9 * 0.1 = 0.41e9; sigma_trial = 0.6e9:
  // d eps_p = (0.6e9 - 0.41e9) / (3 G + H) = 0.19e9 / 130.1e9 = 1.46042e-3
  const auto r = radial_return(0.6e9, kG, model, state_at(0.1));
  const double d_eps_p = (0.6e9 - 0.41e9) / (3.0 * kG + kH);
  EXPECT_NEAR(d_eps_p, 1.46042e-3, 1e-8);
  EXPECT_NEAR(r.plastic_strain_increment, d_eps_p, 1e-15);
  EXPECT_NEAR(r.equivalent_stress, 0.41e9 + kH * d_eps_p, 1e-5);
  EXPECT_NEAR(r.scale, r.equivalent_stress / 0.6e9, 1e-15);
}

TEST(RadialReturn, ElasticBelowTheYieldStress) {
  const auto r = radial_return(0.3e9, kG, taylor_bar_copper(), state_at(0.0));
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.plastic_strain_increment, 0.0);
}

TEST(RadialReturn, NeverOvershootsTheYieldSurface) {
  const VonMisesStrength vm = taylor_bar_copper();
  const JohnsonCookStrength jc(ofhc_copper_jc());
  const SteinbergGuinanStrength sg(ofhc_copper_sg());
  const StrengthModel* models[] = {&vm, &jc, &sg};
  for (const StrengthModel* model : models) {
    for (const double eps_p : {0.0, 1e-4, 0.05, 0.5}) {
      for (const double sigma_trial : {0.2e9, 0.5e9, 1e9, 5e9, 50e9}) {
        const StrengthState state = state_at(eps_p, 1e3, 400.0);
        const double G = model->shear_modulus(state);
        const auto r = radial_return(sigma_trial, G, *model, state);
        StrengthState after = state;
        after.equivalent_plastic_strain += r.plastic_strain_increment;
        const double Y_after = model->yield_stress(after);
        EXPECT_GE(r.plastic_strain_increment, 0.0);
        EXPECT_GE(r.scale, 0.0);
        EXPECT_LE(r.scale, 1.0);
        EXPECT_NEAR(r.equivalent_stress, r.scale * sigma_trial, 1e-12 * sigma_trial);
        if (r.plastic_strain_increment > 0.0) {
          // On the surface, neither outside it nor returned through it to below it.
          EXPECT_NEAR(r.equivalent_stress, Y_after, 1e-10 * sigma_trial)
              << model->name() << " eps_p " << eps_p << " sigma_trial " << sigma_trial;
          EXPECT_NEAR(r.equivalent_stress, sigma_trial - 3.0 * G * r.plastic_strain_increment,
                      1e-10 * sigma_trial);
        } else {
          EXPECT_LE(sigma_trial, model->yield_stress(state));
        }
      }
    }
  }
}

TEST(JohnsonCook, YieldStressAtAStrainRateAndTemperature) {
  const JohnsonCookStrength jc(ofhc_copper_jc());
  // eps_p = 0.2, eps_dot = 1e3 /s (eps_dot_0 = 1 /s), T = 600 K:
  //   A + B eps^n         = 90e6 + 292e6 * 0.2^0.31      = 2.67297e8 Pa
  //   1 + C ln(eps_dot*)  = 1 + 0.025 ln(1000)           = 1.172694
  //   1 - T*^m            = 1 - (302 / 1058)^1.09         = 0.745013
  //   Y                                                   = 2.33530e8 Pa
  const double hardening = 90e6 + 292e6 * std::pow(0.2, 0.31);
  const double rate = 1.0 + 0.025 * std::log(1000.0);
  const double thermal = 1.0 - std::pow((600.0 - 298.0) / (1356.0 - 298.0), 1.09);
  EXPECT_NEAR(hardening, 2.67297e8, 1e3);
  EXPECT_NEAR(rate, 1.172694, 1e-6);
  EXPECT_NEAR(thermal, 0.745013, 1e-6);
  const double Y = jc.yield_stress(state_at(0.2, 1e3, 600.0));
  EXPECT_NEAR(Y, hardening * rate * thermal, 1e-6);
  EXPECT_NEAR(Y, 2.33530e8, 1e3);
}

TEST(JohnsonCook, ReferenceStateGivesA) {
  const JohnsonCookStrength jc(ofhc_copper_jc());
  EXPECT_NEAR(jc.yield_stress(state_at(0.0, 1.0, 298.0)), 90e6, 1e-6);
  // Below the reference rate and below room temperature the factors are 1.
  EXPECT_NEAR(jc.yield_stress(state_at(0.0, 1e-3, 250.0)), 90e6, 1e-6);
}

TEST(JohnsonCook, MeltedMaterialHasNoStrength) {
  const JohnsonCookStrength jc(ofhc_copper_jc());
  EXPECT_EQ(jc.yield_stress(state_at(0.3, 1e4, 1356.0)), 0.0);
  EXPECT_EQ(jc.yield_stress(state_at(0.3, 1e4, 1500.0)), 0.0);
  EXPECT_GT(jc.yield_stress(state_at(0.3, 1e4, 1355.0)), 0.0);
  // The radial return sends a melted particle's deviator to zero: d eps_p = sigma_trial / (3 G).
  const auto r = radial_return(1e8, 46e9, jc, state_at(0.3, 1e4, 1400.0));
  EXPECT_NEAR(r.scale, 0.0, 1e-15);
  EXPECT_NEAR(r.plastic_strain_increment, 1e8 / (3.0 * 46e9), 1e-15);
}

TEST(JohnsonCook, HardeningModulusIsTheDerivativeOfY) {
  const JohnsonCookStrength jc(ofhc_copper_jc());
  const double h = 1e-6;
  const double fd = (jc.yield_stress(state_at(0.2 + h, 1e3, 600.0)) -
                     jc.yield_stress(state_at(0.2 - h, 1e3, 600.0))) /
                    (2.0 * h);
  EXPECT_NEAR(jc.hardening_modulus(state_at(0.2, 1e3, 600.0)), fd, 1e-6 * fd);
  // n < 1: infinite slope at eps_p = 0.
  EXPECT_EQ(jc.hardening_modulus(state_at(0.0)), std::numeric_limits<double>::infinity());
}

TEST(PlasticHeating, TemperatureRiseFromPlasticWork) {
  // chi = 0.9, sigma_eq = 400 MPa, d eps_p = 0.01, rho = 8960, c_p = 383:
  // dT = 0.9 * 400e6 * 0.01 / (8960 * 383) = 3.6e6 / 3 431 680 = 1.04905 K
  const double dT = plastic_heating_temperature_increment({383.0}, 400e6, 0.01, 8960.0);
  EXPECT_NEAR(dT, 0.9 * 400e6 * 0.01 / (8960.0 * 383.0), 1e-14);
  EXPECT_NEAR(dT, 1.04905, 1e-5);
  EXPECT_THROW(plastic_heating_temperature_increment({0.0}, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(plastic_heating_temperature_increment({383.0, 1.5}, 1.0, 1.0, 1.0),
               std::invalid_argument);
}

TEST(SteinbergGuinan, ShearModulusAndYieldAtPressureAndTemperature) {
  const SteinbergGuinanStrength sg(ofhc_copper_sg());
  // p = 10 GPa, eta = 1.05, T = 500 K, eps_p = 0.1:
  //   bracket = 1 + 2.83e-11 * 10e9 / 1.05^(1/3) - 3.77e-4 * (500 - 300) = 1.203035
  //   G = 47.7e9 * 1.203035 = 5.73848e10 Pa
  //   Y = 0.12e9 * (1 + 36 * 0.1)^0.45 * 1.203035 = 0.12e9 * 1.98720 * 1.203035 = 2.86880e8 Pa
  StrengthState state = state_at(0.1, 0.0, 500.0);
  state.pressure = 10e9;
  state.compression = 1.05;
  const double bracket = 1.0 + 2.83e-11 * 10e9 / std::cbrt(1.05) - 3.77e-4 * 200.0;
  EXPECT_NEAR(bracket, 1.203035, 1e-6);
  EXPECT_NEAR(sg.shear_modulus(state), 47.7e9 * bracket, 1e-3);
  EXPECT_NEAR(sg.shear_modulus(state), 5.73848e10, 1e5);
  EXPECT_NEAR(sg.yield_stress(state), 0.12e9 * std::pow(4.6, 0.45) * bracket, 1e-6);
  EXPECT_NEAR(sg.yield_stress(state), 2.86880e8, 1e3);
}

TEST(SteinbergGuinan, YieldIsCappedAtYmax) {
  const SteinbergGuinanStrength sg(ofhc_copper_sg());
  // eps_p = 100: 0.12e9 * 3601^0.45 = 4.78e9 > Y_max = 0.64e9; at p = 0 and T = 300 K the bracket
  // is 1.
  StrengthState state = state_at(100.0, 0.0, 300.0);
  EXPECT_NEAR(sg.yield_stress(state), 0.64e9, 1e-6);
  EXPECT_EQ(sg.hardening_modulus(state), 0.0);
  state.equivalent_plastic_strain = 0.0;
  EXPECT_NEAR(sg.yield_stress(state), 0.12e9, 1e-6);
  EXPECT_NEAR(sg.shear_modulus(state), 47.7e9, 1e-3);
}

TEST(SteinbergGuinan, MeltsAtTheMeltCurve) {
  const SteinbergGuinanStrength sg(ofhc_copper_sg());
  // T_m(eta = 1.05) = 1790 exp(2 * 1.5 (1 - 1/1.05)) 1.05^(2 (2.02 - 1.5 - 1/3)) = 2102.84 K
  EXPECT_NEAR(sg.melt_temperature(1.05), 2102.84, 0.01);
  EXPECT_NEAR(sg.melt_temperature(1.0), 1790.0, 1e-9);
  StrengthState state = state_at(0.1, 0.0, 2200.0);
  state.compression = 1.05;
  EXPECT_EQ(sg.shear_modulus(state), 0.0);
  EXPECT_EQ(sg.yield_stress(state), 0.0);
  state.temperature = 2000.0;  // below the compressed melt temperature, above that at rho0
  EXPECT_GT(sg.yield_stress(state), 0.0);
}

TEST(JaumannRate, PureSpinRotatesTheStressAndKeepsItsInvariants) {
  // Spin about z at omega: v = omega e_z x x, so L = W = [[0, -w, 0], [w, 0, 0], [0, 0, 0]],
  // D = 0. dS/dt = W S - S W has the solution S(t) = Q S0 Q^T with Q the rotation by omega t.
  const double omega = 2.0;
  Mat<3> L = Mat<3>::Zero();
  L(0, 1) = -omega;
  L(1, 0) = omega;
  Mat<3> S0;
  S0 << 3.0, 1.0, 0.5, 1.0, -1.0, 0.2, 0.5, 0.2, -2.0;
  // d(S:S)/dt = 2 S : (W S - S W) = 0 exactly, and the trace stays zero.
  const Mat<3> rate0 = jaumann_deviatoric_stress_rate<3>(S0, L, 1e10);
  EXPECT_NEAR((S0.array() * rate0.array()).sum(), 0.0, 1e-12);
  EXPECT_NEAR(rate0.trace(), 0.0, 1e-12);
  // A quarter turn with classical RK4 on the rate.
  const double t_end = 0.5 * std::numbers::pi / omega;
  const int n = 2000;
  const double dt = t_end / n;
  Mat<3> S = S0;
  auto f = [&](const Mat<3>& s) { return jaumann_deviatoric_stress_rate<3>(s, L, 1e10); };
  for (int k = 0; k < n; ++k) {
    const Mat<3> k1 = f(S);
    const Mat<3> k2 = f(S + 0.5 * dt * k1);
    const Mat<3> k3 = f(S + 0.5 * dt * k2);
    const Mat<3> k4 = f(S + dt * k3);
    S += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  // Q = rotation by pi/2 about z: (x, y) -> (-y, x); S_xx <- S_yy, S_yy <- S_xx, S_xy <- -S_xy.
  Mat<3> Q;
  Q << 0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;
  const Mat<3> expected = Q * S0 * Q.transpose();
  EXPECT_NEAR(expected(0, 0), -1.0, 1e-15);
  EXPECT_NEAR(expected(0, 1), -1.0, 1e-15);
  EXPECT_LT((S - expected).norm(), 1e-10);
  EXPECT_NEAR(S.trace(), 0.0, 1e-12);
  EXPECT_NEAR(S.squaredNorm(), S0.squaredNorm(), 1e-10);
  EXPECT_NEAR(S.determinant(), S0.determinant(), 1e-10);
}

TEST(JaumannRate, PlaneStrainSpinKeepsTheEquivalentStress) {
  // 2D: spin in the plane, L = [[0, -w], [w, 0]]; the in-plane block turns, S_zz = -tr S stays.
  const double omega = 3.0;
  Mat<2> L;
  L << 0.0, -omega, omega, 0.0;
  Mat<2> S0;
  S0 << 2.0, 0.7, 0.7, 0.5;  // S_zz = -2.5
  const double t_end = 0.25;
  const int n = 1000;
  const double dt = t_end / n;
  Mat<2> S = S0;
  auto f = [&](const Mat<2>& s) { return jaumann_deviatoric_stress_rate<2>(s, L, 1e10); };
  for (int k = 0; k < n; ++k) {
    const Mat<2> k1 = f(S);
    const Mat<2> k2 = f(S + 0.5 * dt * k1);
    const Mat<2> k3 = f(S + 0.5 * dt * k2);
    const Mat<2> k4 = f(S + dt * k3);
    S += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const double angle = omega * t_end;
  Mat<2> Q;
  Q << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  EXPECT_LT((S - Q * S0 * Q.transpose()).norm(), 1e-10);
  EXPECT_NEAR(S.trace(), S0.trace(), 1e-12);
  EXPECT_NEAR(von_mises_stress<2>(S), von_mises_stress<2>(S0), 1e-10);
}

TEST(JaumannRate, DeviatoricPartOfTheRateOfDeformation) {
  // L = diag(a, b, c) + symmetric shear: dS/dt = 2 G (D - tr(D)/3 I) with no rotation.
  Mat<3> L = Mat<3>::Zero();
  L.diagonal() << 3.0, 1.0, -1.0;  // tr D = 3
  L(0, 2) = L(2, 0) = 0.5;
  const Mat<3> rate = jaumann_deviatoric_stress_rate<3>(Mat<3>::Zero(), L, 10.0);
  EXPECT_NEAR(rate(0, 0), 2.0 * 10.0 * (3.0 - 1.0), 1e-12);
  EXPECT_NEAR(rate(1, 1), 0.0, 1e-12);
  EXPECT_NEAR(rate(2, 2), 2.0 * 10.0 * (-1.0 - 1.0), 1e-12);
  EXPECT_NEAR(rate(0, 2), 2.0 * 10.0 * 0.5, 1e-12);
}

TEST(ElasticAndHydrodynamic, LimitsOfTheStressUpdate) {
  Mat<3> L = Mat<3>::Zero();
  L(0, 0) = 1e3;
  // Elastic never yields: after eps = 0.5, S_xx = 2 G (2/3) eps.
  const ElasticStrength elastic({1e9});
  Mat<3> S = Mat<3>::Zero();
  for (int k = 0; k < 500; ++k)
    update_deviatoric_stress<3>(S, L, 1e-6, elastic, state_at(0.0));
  EXPECT_NEAR(S(0, 0), 2.0 * 1e9 * (2.0 / 3.0) * 0.5, 1e-3);
  // Hydrodynamic: no deviatoric stress at all.
  const HydrodynamicStrength fluid;
  Mat<3> S_fluid = Mat<3>::Zero();
  const auto r = update_deviatoric_stress<3>(S_fluid, L, 1e-6, fluid, state_at(0.0));
  EXPECT_EQ(S_fluid.norm(), 0.0);
  EXPECT_EQ(r.plastic_strain_increment, 0.0);
}

TEST(StrengthModels, LongitudinalSoundSpeed) {
  // Rubber of case C3 (docs/validation.md): K = rho0 c0^2, G = 0.22 rho0 c0^2, so
  // c_L = sqrt((K + 4G/3) / rho0) = c0 sqrt(1 + 4 * 0.22 / 3) = 852 * 1.137248 = 968.93 m/s.
  const double rho0 = 1010.0;
  const double c0 = 852.0;
  const double c_L = longitudinal_sound_speed(c0, 0.22 * rho0 * c0 * c0, rho0);
  EXPECT_NEAR(c_L, c0 * std::sqrt(1.0 + 4.0 * 0.22 / 3.0), 1e-10);
  EXPECT_NEAR(c_L, 968.93, 0.01);
  EXPECT_EQ(longitudinal_sound_speed(c0, 0.0, rho0), c0);
}

TEST(StrengthModels, RejectInvalidParameters) {
  EXPECT_THROW(VonMisesStrength({0.0, 1e8, 0.0}), std::invalid_argument);
  EXPECT_THROW(ElasticStrength({-1.0}), std::invalid_argument);
  auto jc = ofhc_copper_jc();
  jc.melt_temperature = 200.0;
  EXPECT_THROW(JohnsonCookStrength{jc}, std::invalid_argument);
  auto sg = ofhc_copper_sg();
  sg.Y_max = 0.0;
  EXPECT_THROW(SteinbergGuinanStrength{sg}, std::invalid_argument);
  // A bilinear curve: E = 117 GPa, E_t = 0.1 GPa -> H = E E_t / (E - E_t) = 0.100085 GPa.
  EXPECT_NEAR(plastic_modulus_from_tangent(117e9, 0.1e9), 117e9 * 0.1e9 / 116.9e9, 1e-3);
}

}  // namespace
}  // namespace shard
