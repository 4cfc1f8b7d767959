// Unit tests of the exact Riemann solution (Toro, 3rd ed., chapter 4) against the values in
// section B of docs/validation.md and Toro's table 4.2, and of the shock-tube analysis
// functions on synthetic profiles with known answers.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "support/exact_riemann.hpp"
#include "support/shock_tube_analysis.hpp"

namespace shard::testing {
namespace {

constexpr double gamma_air = 1.4;

/// |actual - expected| <= 5e-6 |expected|, the accuracy asked of the star values.
void expect_relative(double actual, double expected, double tolerance = 5e-6) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected)) << "expected " << expected;
}

// ---------------------------------------------------------------------------------------------
// docs/validation.md, case B1: Sod, (1, 0, 1) / (0.125, 0, 0.1), gamma 1.4, diaphragm 0.5, t = 0.2.

ExactRiemannSolution sod() {
  return {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, gamma_air, 0.5};
}

TEST(ExactRiemann, SodStarRegionMatchesCasesB1) {
  const ExactRiemannSolution s = sod();
  expect_relative(s.p_star(), 0.303130);
  expect_relative(s.u_star(), 0.927453);
  expect_relative(s.rho_star_left(), 0.426319);
  expect_relative(s.rho_star_right(), 0.265574);
  EXPECT_FALSE(s.left_is_shock());
  EXPECT_TRUE(s.right_is_shock());
}

TEST(ExactRiemann, SodWavePositionsMatchCasesB1) {
  const ExactRiemannSolution s = sod();
  const double t = 0.2;
  EXPECT_NEAR(s.left_head(t), 0.26336, 5e-6);
  EXPECT_NEAR(s.left_tail(t), 0.48595, 5e-6);
  EXPECT_NEAR(s.contact(t), 0.68549, 5e-6);
  EXPECT_NEAR(s.right_wave(t), 0.85043, 5e-6);
  EXPECT_DOUBLE_EQ(s.right_head(t), s.right_tail(t));
}

TEST(ExactRiemann, SodSampledRegionsAreTheConstantStates) {
  const ExactRiemannSolution s = sod();
  const double t = 0.2;
  const GasState undisturbed_left = s.sample(0.1, t);
  EXPECT_EQ(undisturbed_left.rho, 1.0);
  EXPECT_EQ(undisturbed_left.u, 0.0);
  EXPECT_EQ(undisturbed_left.p, 1.0);
  const GasState star_left = s.sample(0.6, t);
  EXPECT_EQ(star_left.rho, s.rho_star_left());
  EXPECT_EQ(star_left.u, s.u_star());
  EXPECT_EQ(star_left.p, s.p_star());
  const GasState star_right = s.sample(0.8, t);
  EXPECT_EQ(star_right.rho, s.rho_star_right());
  EXPECT_EQ(star_right.p, s.p_star());
  const GasState undisturbed_right = s.sample(0.9, t);
  EXPECT_EQ(undisturbed_right.rho, 0.125);
  EXPECT_EQ(undisturbed_right.p, 0.1);
}

TEST(ExactRiemann, SodFanMatchesTheClosedFormFanSolution) {
  const ExactRiemannSolution s = sod();
  const double t = 0.2;
  const double x = 0.4;  // between head 0.26336 and tail 0.48595
  const double g = gamma_air;
  const double c_L = std::sqrt(g * 1.0 / 1.0);
  const double S = (x - 0.5) / t;
  // Left fan (Toro eq. 4.56) written through the fan sound speed: along the C- characteristic
  // u - c = S and the Riemann invariant u + 2 c / (g - 1) = 2 c_L / (g - 1) of the left state.
  const double c = 2.0 / (g + 1.0) * c_L - (g - 1.0) / (g + 1.0) * S;
  const double u = S + c;
  const double rho = 1.0 * std::pow(c / c_L, 2.0 / (g - 1.0));
  const double p = 1.0 * std::pow(c / c_L, 2.0 * g / (g - 1.0));
  const GasState W = s.sample(x, t);
  EXPECT_NEAR(W.rho, rho, 1e-13);
  EXPECT_NEAR(W.u, u, 1e-13);
  EXPECT_NEAR(W.p, p, 1e-13);
  // The same state checked through its invariants: isentropic, and u - c equals the ray speed.
  EXPECT_NEAR(W.p / std::pow(W.rho, g), 1.0, 1e-13);
  EXPECT_NEAR(W.u - sound_speed(W, g), S, 1e-13);
  EXPECT_NEAR(W.u + 2.0 * sound_speed(W, g) / (g - 1.0), 2.0 * c_L / (g - 1.0), 1e-13);
}

TEST(ExactRiemann, SodFanJoinsContinuouslyAtHeadAndTail) {
  const ExactRiemannSolution s = sod();
  const double t = 0.2;
  const double eps = 1e-10;
  const GasState head_in = s.sample(s.left_head(t) + eps, t);
  EXPECT_NEAR(head_in.rho, 1.0, 1e-8);
  EXPECT_NEAR(head_in.u, 0.0, 1e-8);
  EXPECT_NEAR(head_in.p, 1.0, 1e-8);
  const GasState tail_in = s.sample(s.left_tail(t) - eps, t);
  EXPECT_NEAR(tail_in.rho, s.rho_star_left(), 1e-8);
  EXPECT_NEAR(tail_in.u, s.u_star(), 1e-8);
  EXPECT_NEAR(tail_in.p, s.p_star(), 1e-8);
}

TEST(ExactRiemann, SodShockSatisfiesRankineHugoniot) {
  const ExactRiemannSolution s = sod();
  const double S = s.right_head_speed();
  const GasState R = s.right();
  const GasState star = s.star_right();
  // Mass, momentum and energy fluxes in the shock frame are continuous (Toro section 3.1.3).
  const double m = R.rho * (R.u - S);
  EXPECT_NEAR(star.rho * (star.u - S), m, 1e-13);
  EXPECT_NEAR(star.rho * (star.u - S) * (star.u - S) + star.p, m * (R.u - S) + R.p, 1e-13);
  const auto h = [](const GasState& W) {
    return gamma_air / (gamma_air - 1.0) * W.p / W.rho;  // specific enthalpy
  };
  EXPECT_NEAR(h(star) + 0.5 * (star.u - S) * (star.u - S), h(R) + 0.5 * (R.u - S) * (R.u - S),
              1e-13);
}

TEST(ExactRiemann, SpecificInternalEnergyOfIdealGas) {
  EXPECT_DOUBLE_EQ(specific_internal_energy({1.0, 0.0, 1.0}, 1.4), 2.5);
  EXPECT_DOUBLE_EQ(specific_internal_energy({0.125, 0.0, 0.1}, 1.4), 2.0);
  EXPECT_DOUBLE_EQ(sound_speed({1.0, 0.0, 1.4}, 1.4), std::sqrt(1.96));
}

// ---------------------------------------------------------------------------------------------
// docs/validation.md, cases B2 and B3.

TEST(ExactRiemann, WeakShockTubeMatchesCasesB2) {
  const ExactRiemannSolution s{{1.0, 0.0, 1.0}, {0.8, 0.0, 0.8}, gamma_air, 0.5};
  expect_relative(s.p_star(), 0.893626);
  expect_relative(s.u_star(), 0.094294);
  expect_relative(s.rho_star_left(), 0.922808);
  expect_relative(s.rho_star_right(), 0.865776);
  EXPECT_FALSE(s.left_is_shock());
  EXPECT_TRUE(s.right_is_shock());
  const double t = 0.2;
  EXPECT_NEAR(s.right_wave(t), 0.74823, 5e-6);
  EXPECT_NEAR(s.contact(t), 0.51886, 5e-6);
}

TEST(ExactRiemann, MonaghanGingoldTubeMatchesCasesB3) {
  const ExactRiemannSolution s{{1.0, 0.0, 1.0}, {0.25, 0.0, 0.1795}, gamma_air, 0.0};
  expect_relative(s.p_star(), 0.429346);
  expect_relative(s.u_star(), 0.673103);
  expect_relative(s.rho_star_left(), 0.546663);
  expect_relative(s.rho_star_right(), 0.457328);
  EXPECT_TRUE(s.right_is_shock());
  EXPECT_NEAR(s.right_wave(0.15), 0.22271, 5e-6);
}

// ---------------------------------------------------------------------------------------------
// Toro's tests 1-5 (section 4.3.3, table 4.1 data, table 4.2 star pressures).

struct ToroTest {
  GasState left;
  GasState right;
  double p_star;      ///< table 4.2, as printed
  double last_digit;  ///< unit of the last printed digit
};

TEST(ExactRiemann, StarPressuresMatchToroTable42) {
  // Tolerance: half a unit in the last printed digit, or 5e-6 relative where that is looser. The
  // table's 1691.64 for test 5 is 4.1e-6 relative below the converged root 1691.64696 of its
  // (themselves rounded) data; the other four agree to the printed digits.
  const std::array<ToroTest, 5> tests{{
      {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 1e-5},
      {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 1e-5},
      {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 1e-3},
      {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, 1e-4},
      {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 1e-2},
  }};
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const ExactRiemannSolution s{tests[k].left, tests[k].right, gamma_air, 0.5};
    const double tolerance = std::max(0.5 * tests[k].last_digit, 5e-6 * tests[k].p_star);
    EXPECT_NEAR(s.p_star(), tests[k].p_star, tolerance) << "Toro test " << k + 1;
  }
}

TEST(ExactRiemann, ToroTest5DataAreTheStarStatesOfTests3And4) {
  // Toro section 4.3.3: the data of test 5 are the right star state of test 3 and the left star
  // state of test 4, printed to six digits.
  const ExactRiemannSolution t3{{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, gamma_air, 0.5};
  EXPECT_NEAR(t3.rho_star_right(), 5.99924, 5e-6);
  EXPECT_NEAR(t3.u_star(), 19.5975, 5e-5);
  EXPECT_NEAR(t3.p_star(), 460.894, 5e-4);
  EXPECT_FALSE(t3.left_is_shock());
  EXPECT_TRUE(t3.right_is_shock());
  const ExactRiemannSolution t4{{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, gamma_air, 0.5};
  EXPECT_NEAR(t4.rho_star_left(), 5.99242, 5e-6);
  EXPECT_NEAR(t4.u_star(), -6.19633, 5e-6);
  EXPECT_NEAR(t4.p_star(), 46.0950, 5e-5);
  EXPECT_TRUE(t4.left_is_shock());
  EXPECT_FALSE(t4.right_is_shock());
  const ExactRiemannSolution t5{
      {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, gamma_air, 0.5};
  EXPECT_TRUE(t5.left_is_shock());
  EXPECT_TRUE(t5.right_is_shock());
}

TEST(ExactRiemann, TwoRarefactionsOfToroTest2AreSymmetric) {
  const ExactRiemannSolution s{{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, gamma_air, 0.5};
  EXPECT_FALSE(s.left_is_shock());
  EXPECT_FALSE(s.right_is_shock());
  EXPECT_NEAR(s.u_star(), 0.0, 1e-14);
  EXPECT_NEAR(s.rho_star_left(), s.rho_star_right(), 1e-14);
  // The right fan mirrors the left one.
  const GasState W_L = s.sample(0.5 - 0.1, 0.15);
  const GasState W_R = s.sample(0.5 + 0.1, 0.15);
  EXPECT_NEAR(W_L.rho, W_R.rho, 1e-14);
  EXPECT_NEAR(W_L.u, -W_R.u, 1e-14);
  EXPECT_NEAR(W_L.p, W_R.p, 1e-14);
}

TEST(ExactRiemann, MirroredDataGiveTheMirroredSolution) {
  // Toro test 4 is test 3 mirrored with left and right pressures 0.01 / 100 (not exactly the
  // mirror of 1000 / 0.01), so mirror the Sod data instead: u -> -u, x -> 2 x0 - x.
  const ExactRiemannSolution s = sod();
  const ExactRiemannSolution m{{0.125, 0.0, 0.1}, {1.0, 0.0, 1.0}, gamma_air, 0.5};
  EXPECT_NEAR(m.p_star(), s.p_star(), 1e-14);
  EXPECT_NEAR(m.u_star(), -s.u_star(), 1e-14);
  EXPECT_NEAR(m.rho_star_left(), s.rho_star_right(), 1e-14);
  EXPECT_NEAR(m.rho_star_right(), s.rho_star_left(), 1e-14);
  EXPECT_TRUE(m.left_is_shock());
  EXPECT_FALSE(m.right_is_shock());
  for (double x = 0.005; x < 1.0; x += 0.01) {
    const GasState a = s.sample(x, 0.2);
    const GasState b = m.sample(1.0 - x, 0.2);
    EXPECT_NEAR(a.rho, b.rho, 1e-13) << "x = " << x;
    EXPECT_NEAR(a.u, -b.u, 1e-13) << "x = " << x;
    EXPECT_NEAR(a.p, b.p, 1e-13) << "x = " << x;
  }
}

TEST(ExactRiemann, InitialDataAtTimeZero) {
  const ExactRiemannSolution s = sod();
  EXPECT_EQ(s.sample(0.49, 0.0).rho, 1.0);
  EXPECT_EQ(s.sample(0.51, 0.0).rho, 0.125);
  EXPECT_THROW((void)s.sample(0.5, -1.0), std::invalid_argument);
}

TEST(ExactRiemann, RejectsVacuumAndInvalidData) {
  // Strong rarefactions: Delta u = 20 exceeds 2 (c_L + c_R) / (gamma - 1) = 11.8.
  EXPECT_THROW((ExactRiemannSolution{{1.0, -10.0, 1.0}, {1.0, 10.0, 1.0}, gamma_air, 0.0}),
               std::domain_error);
  EXPECT_THROW((ExactRiemannSolution{{0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, gamma_air, 0.0}),
               std::invalid_argument);
  EXPECT_THROW((ExactRiemannSolution{{1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.0, 0.0}),
               std::invalid_argument);
}

TEST(ExactRiemann, UniformDataGiveNoWaves) {
  const ExactRiemannSolution s{{1.0, 0.3, 1.0}, {1.0, 0.3, 1.0}, gamma_air, 0.0};
  EXPECT_NEAR(s.p_star(), 1.0, 1e-14);
  EXPECT_NEAR(s.u_star(), 0.3, 1e-14);
  EXPECT_NEAR(s.sample(0.01, 1.0).rho, 1.0, 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Shock-tube analysis on synthetic profiles.

/// Particle positions on [0, 1] with spacing 1 / n (cell centres), shuffled so that the analysis
/// cannot rely on the order.
std::vector<double> shuffled_positions(std::size_t n, unsigned seed = 7) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
  std::mt19937 generator(seed);
  std::ranges::shuffle(x, generator);
  return x;
}

/// Step from `left` to `right` smoothed by tanh over width w, centred on x_c: by symmetry it
/// crosses the mid value exactly at x_c, where its curvature vanishes.
std::vector<double> smoothed_step(const std::vector<double>& x, double x_c, double w, double left,
                                  double right) {
  std::vector<double> v(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    v[i] = left + (right - left) * 0.5 * (1.0 + std::tanh((x[i] - x_c) / w));
  return v;
}

TEST(ShockTubeAnalysis, L1ErrorOfTheExactProfileIsZeroAndOfAnOffsetIsTheOffset) {
  const ExactRiemannSolution s = sod();
  const double t = 0.2;
  const std::vector<double> x = shuffled_positions(400);
  std::vector<double> rho(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    rho[i] = s.sample(x[i], t).rho;
  EXPECT_EQ(l1_density_error(x, rho, s, t, 0.0, 1.0), 0.0);
  // +0.01 inside [0.2, 0.8], +1 outside: only the window counts.
  for (std::size_t i = 0; i < x.size(); ++i)
    rho[i] += (x[i] >= 0.2 && x[i] <= 0.8) ? 0.01 : 1.0;
  EXPECT_NEAR(l1_density_error(x, rho, s, t, 0.2, 0.8), 0.01, 1e-12);
  // Alternating signs: the mean of |error| is still 0.01.
  for (std::size_t i = 0; i < x.size(); ++i)
    rho[i] = s.sample(x[i], t).rho + (i % 2 == 0 ? 0.01 : -0.01);
  EXPECT_NEAR(l1_density_error(x, rho, s, t, 0.0, 1.0), 0.01, 1e-12);
  EXPECT_THROW((void)l1_density_error(x, rho, s, t, 2.0, 3.0), std::invalid_argument);
}

TEST(ShockTubeAnalysis, PlateauMedianMinMaxAndCount) {
  const std::vector<double> x{0.9, 0.1, 0.5, 0.45, 0.55, 0.6, 0.4};
  const std::vector<double> v{9.0, -9.0, 3.0, 1.0, 2.0, 7.0, 5.0};
  const PlateauMeasure odd = plateau_value(x, v, 0.4, 0.6);  // 5, 1, 3, 2, 7
  EXPECT_EQ(odd.count, 5U);
  EXPECT_EQ(odd.median, 3.0);
  EXPECT_EQ(odd.min, 1.0);
  EXPECT_EQ(odd.max, 7.0);
  const PlateauMeasure even = plateau_value(x, v, 0.42, 0.6);  // 1, 3, 2, 7
  EXPECT_EQ(even.count, 4U);
  EXPECT_EQ(even.median, 2.5);
  EXPECT_THROW((void)plateau_value(x, v, 0.2, 0.3), std::invalid_argument);
}

TEST(ShockTubeAnalysis, PlateauOfTheExactSodProfileIsTheStarValue) {
  const ExactRiemannSolution s = sod();
  const std::vector<double> x = shuffled_positions(1000);
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    p[i] = s.sample(x[i], 0.2).p;
  const PlateauMeasure star = plateau_value(x, p, 0.52, 0.82);
  EXPECT_DOUBLE_EQ(star.median, s.p_star());
  EXPECT_DOUBLE_EQ(star.min, s.p_star());
  EXPECT_DOUBLE_EQ(star.max, s.p_star());
}

TEST(ShockTubeAnalysis, ShockPositionOfASmoothedStep) {
  const std::vector<double> x = shuffled_positions(500);  // spacing 0.002
  const double x_shock = 0.7131;
  const std::vector<double> rho = smoothed_step(x, x_shock, 0.004, 0.265574, 0.125);
  EXPECT_NEAR(shock_position(x, rho, 0.125, 0.265574), x_shock, 1e-5);
  // Pressure instead of density: same crossing.
  const std::vector<double> p = smoothed_step(x, x_shock, 0.004, 0.30313, 0.1);
  EXPECT_NEAR(shock_position(x, p, 0.1, 0.30313), x_shock, 1e-5);
}

TEST(ShockTubeAnalysis, ShockPositionIsExactOnALinearRamp) {
  std::vector<double> x{0.0, 0.3, 0.1, 0.2, 0.4};
  std::vector<double> v(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    v[i] = 1.0 - 2.0 * x[i];  // mid 0.5 at x = 0.25
  EXPECT_NEAR(shock_position(x, v, 0.0, 1.0), 0.25, 1e-15);
}

TEST(ShockTubeAnalysis, ShockSearchFromTheRightIgnoresCrossingsFurtherLeft) {
  // A Sod-like density profile: 1 -> 0.45 at x = 0.3, 0.45 -> 0.25 at 0.68, 0.25 -> 0.125 at 0.85.
  const std::vector<double> x = shuffled_positions(1000);
  std::vector<double> rho = smoothed_step(x, 0.3, 0.01, 1.0, 0.45);
  const std::vector<double> contact = smoothed_step(x, 0.68, 0.003, 0.0, -0.2);
  const std::vector<double> shock = smoothed_step(x, 0.85, 0.003, 0.0, -0.125);
  for (std::size_t i = 0; i < x.size(); ++i)
    rho[i] += contact[i] + shock[i];
  EXPECT_NEAR(shock_position(x, rho, 0.125, 0.25), 0.85, 1e-4);
  // The contact mid value 0.35 is not crossed by the shock: the search walks past it.
  EXPECT_NEAR(level_crossing(x, rho, 0.35, SearchFrom::right), 0.68, 1e-4);
  // A left-moving shock searched from the left.
  std::vector<double> mirrored_x(x);
  for (double& xi : mirrored_x)
    xi = 1.0 - xi;
  EXPECT_NEAR(shock_position(mirrored_x, rho, 0.125, 0.25, SearchFrom::left), 0.15, 1e-4);
  EXPECT_THROW((void)shock_position(x, rho, 10.0, 12.0), std::runtime_error);
}

TEST(ShockTubeAnalysis, LevelCrossingFromEitherEnd) {
  // cos(4 pi x) crosses zero at 0.125, 0.375, 0.625 and 0.875.
  const std::vector<double> x = shuffled_positions(2000);
  std::vector<double> v(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    v[i] = std::cos(4.0 * std::numbers::pi * x[i]);
  EXPECT_NEAR(level_crossing(x, v, 0.0, SearchFrom::right), 0.875, 1e-6);
  EXPECT_NEAR(level_crossing(x, v, 0.0, SearchFrom::left), 0.125, 1e-6);
  EXPECT_NEAR(level_crossing(x, v, 0.0, SearchFrom::right, 0.2, 0.7), 0.625, 1e-6);
  EXPECT_NEAR(level_crossing(x, v, 0.0, SearchFrom::left, 0.2, 0.7), 0.375, 1e-6);
}

TEST(ShockTubeAnalysis, ContactPositionOfASmoothedStep) {
  const std::vector<double> x = shuffled_positions(800);
  const double x_contact = 0.68549;
  const std::vector<double> rho = smoothed_step(x, x_contact, 0.01, 0.426319, 0.265574);
  EXPECT_NEAR(contact_position(x, rho, 0.426319, 0.265574), x_contact, 1e-5);
}

TEST(ShockTubeAnalysis, ContactPositionAveragesTheWigglesAndHonoursTheWindow) {
  // A sharp step after x = 0.5 on a 0.01 grid, with a one-particle dip at x = 0.48 that crosses the
  // mid value twice more.
  std::vector<double> x;
  std::vector<double> rho;
  for (int i = 0; i <= 100; ++i) {
    x.push_back(0.01 * i);
    rho.push_back(i <= 50 ? 1.0 : 0.0);
  }
  rho[48] = 0.0;  // dips below the mid value 0.5 at x = 0.48
  // Crossings: between 0.47 and 0.48 (0.475), 0.48 and 0.49 (0.485), 0.50 and 0.51 (0.505).
  EXPECT_NEAR(contact_position(x, rho, 1.0, 0.0), 0.5 * (0.475 + 0.505), 1e-14);
  // A window that leaves the wiggle out sees the step only.
  EXPECT_NEAR(contact_position(x, rho, 1.0, 0.0, 0.49, 0.6), 0.505, 1e-14);
  EXPECT_THROW((void)contact_position(x, rho, 1.0, 0.0, 0.6, 0.9), std::runtime_error);
}

TEST(ShockTubeAnalysis, ObservedOrderOfHalvingSpacings) {
  EXPECT_NEAR(observed_order(std::vector<double>{1.0, 0.5, 0.25}), 1.0, 1e-14);
  EXPECT_NEAR(observed_order(std::vector<double>{1.0, 0.25, 0.0625}), 2.0, 1e-14);
  EXPECT_NEAR(observed_order(std::vector<double>{0.3, 0.3, 0.3}), 0.0, 1e-14);
  // Diverging errors give a negative order.
  EXPECT_NEAR(observed_order(std::vector<double>{0.1, 0.2, 0.4}), -1.0, 1e-14);
  // Least squares with three halvings: the slope is log2(e_N / e_4N) / 2, whatever e_2N.
  EXPECT_NEAR(observed_order(std::vector<double>{0.08, 0.05, 0.02}), 1.0, 1e-14);
  EXPECT_NEAR(observed_order(std::vector<double>{0.08, 0.03, 0.01}), 1.5, 1e-14);
}

TEST(ShockTubeAnalysis, ObservedOrderWithExplicitSpacings) {
  const std::vector<double> h{0.01, 0.004, 0.001};
  std::vector<double> e(h.size());
  for (std::size_t k = 0; k < h.size(); ++k)
    e[k] = 3.0 * std::pow(h[k], 0.8);
  EXPECT_NEAR(observed_order(h, e), 0.8, 1e-13);
  EXPECT_THROW((void)observed_order(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW((void)observed_order(std::vector<double>{1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)observed_order(h, std::vector<double>{1.0, 0.5}), std::invalid_argument);
}

}  // namespace
}  // namespace shard::testing
