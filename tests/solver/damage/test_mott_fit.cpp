// The Mott fit (damage/mott_fit.hpp) recovers m0 and N0 from masses drawn exactly from the
// distribution, refuses too few fragments, and flags a fit that is under-determined (too few
// fragments, or a jackknife standard error of m0 above half of m0).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "shard/damage/mott_fit.hpp"

namespace shard {
namespace {

TEST(MottFit, RecoversTheParametersOfAnExactMottSet) {
  // N(>=m_k) = k = N0 exp(-sqrt(2 m_k / m0)): m_k = m0 / 2 ln(N0 / k)^2, k = 1..N0 - 1.
  const double m0 = 0.37, N0 = 200.0;
  std::vector<double> masses;
  for (int k = 1; k < 200; ++k)
    masses.push_back(0.5 * m0 * std::pow(std::log(N0 / k), 2));
  const MottFit fit = fit_mott_distribution(masses);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.m0 / m0, 1.0, 1e-10);
  EXPECT_NEAR(fit.N0 / N0, 1.0, 1e-10);
  EXPECT_NEAR(fit.correlation, -1.0, 1e-12);
  EXPECT_EQ(fit.fragments, 199u);
  // The jackknife error of n fragments against the large-sample error of m0 for a Mott sample:
  // sqrt(m) is exponential with rate sqrt(2 / m0), whose maximum-likelihood estimate has a
  // relative error 1 / sqrt(n), so m0's is 2 / sqrt(n) (14 % for 199). Leaving out one of the
  // heaviest fragments shifts every lighter one's rank, which is what the jackknife sees: within a
  // factor of 2 of that error, and below the 50 % flag.
  const double large_sample = 2.0 / std::sqrt(199.0);
  EXPECT_GT(fit.m0_error / fit.m0, 0.5 * large_sample);
  EXPECT_LT(fit.m0_error / fit.m0, 2.0 * large_sample);
  EXPECT_TRUE(fit.well_determined);
}

// The jackknife standard error against its definition, computed here by refitting with each
// fragment left out (the fit of the remaining masses through fit_mott_distribution itself).
TEST(MottFit, JackknifeErrorIsTheSpreadOfTheLeaveOneOutFits) {
  const std::vector<double> masses = {0.9, 0.71, 0.52, 0.50, 0.33, 0.30, 0.21, 0.12, 0.11,
                                      0.08, 0.05, 0.049, 0.02, 0.011};
  const MottFit fit = fit_mott_distribution(masses);
  ASSERT_TRUE(fit.valid);
  std::vector<double> refits;
  for (std::size_t j = 0; j < masses.size(); ++j) {
    std::vector<double> rest;
    for (std::size_t k = 0; k < masses.size(); ++k)
      if (k != j) rest.push_back(masses[k]);
    const MottFit refit = fit_mott_distribution(rest);
    ASSERT_TRUE(refit.valid);
    refits.push_back(refit.m0);
  }
  double mean = 0.0, spread = 0.0;
  for (const double m0 : refits)
    mean += m0 / static_cast<double>(refits.size());
  for (const double m0 : refits)
    spread += (m0 - mean) * (m0 - mean);
  const double n = static_cast<double>(refits.size());
  EXPECT_NEAR(fit.m0_error, std::sqrt((n - 1.0) / n * spread), 1e-12 * fit.m0);
}

TEST(MottFit, FlagsAFitOnFewFragmentsAsUnderDetermined) {
  // Three fragments give a fit (N0 and m0 through three points) but no leave-one-out refits.
  const MottFit three = fit_mott_distribution(std::vector<double>{3.0, 1.0, 0.2});
  ASSERT_TRUE(three.valid);
  EXPECT_FALSE(three.well_determined);
  EXPECT_TRUE(std::isinf(three.m0_error));
  // Nine fragments of an exact Mott set: the error is small, but nine is below the minimum.
  std::vector<double> nine;
  for (int k = 1; k <= 9; ++k)
    nine.push_back(0.5 * std::pow(std::log(10.0 / k), 2));
  const MottFit fit_nine = fit_mott_distribution(nine);
  ASSERT_TRUE(fit_nine.valid);
  EXPECT_LT(nine.size(), kMottFitMinFragments);
  EXPECT_FALSE(fit_nine.well_determined);
}

TEST(MottFit, FlagsAFitThatOneFragmentMoves) {
  // Twelve fragments: eleven of one mass scale and one much heavier piece, which alone sets the
  // slope; leaving it out changes m0 many-fold, so the standard error exceeds half of m0.
  std::vector<double> masses(11, 0.0);
  for (std::size_t k = 0; k < masses.size(); ++k)
    masses[k] = 0.010 + 0.001 * static_cast<double>(k);
  masses.push_back(5.0);
  const MottFit fit = fit_mott_distribution(masses);
  ASSERT_TRUE(fit.valid);
  EXPECT_GE(fit.fragments, kMottFitMinFragments);
  EXPECT_GT(fit.m0_error, kMottFitMaxRelativeError * fit.m0);
  EXPECT_FALSE(fit.well_determined);
}

TEST(MottFit, NeedsThreeFragmentsOfDifferentMasses) {
  EXPECT_FALSE(fit_mott_distribution(std::vector<double>{1.0, 2.0}).valid);
  EXPECT_FALSE(fit_mott_distribution(std::vector<double>{1.0, 1.0, 1.0, 1.0}).valid);
  const MottFit one = fit_mott_distribution(std::vector<double>{3.0});
  EXPECT_FALSE(one.valid);
  EXPECT_EQ(one.mean_mass, 3.0);
}

}  // namespace
}  // namespace shard
