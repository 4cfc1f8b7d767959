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
  const std::vector<double> masses = {0.9,  0.71, 0.52, 0.50, 0.33,  0.30, 0.21,
                                      0.12, 0.11, 0.08, 0.05, 0.049, 0.02, 0.011};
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

// Equal masses share N(>=m): three fragments of 1.0 and one of 2.0 are the points (sqrt 2, ln 1)
// and (1, ln 4) three times, whose line has the slope ln 4 / (1 - sqrt 2).
TEST(MottFit, EqualMassesShareTheirCumulativeCount) {
  const MottFit fit = fit_mott_distribution(std::vector<double>{1.0, 2.0, 1.0, 1.0});
  ASSERT_TRUE(fit.valid);
  const double slope = std::log(4.0) / (1.0 - std::sqrt(2.0));
  EXPECT_NEAR(fit.m0, 2.0 / (slope * slope), 1e-12);
  EXPECT_NEAR(std::log(fit.N0), std::log(4.0) - slope, 1e-12);
}

TEST(MottFit, NeedsThreeFragmentsOfDifferentMasses) {
  EXPECT_FALSE(fit_mott_distribution(std::vector<double>{1.0, 2.0}).valid);
  EXPECT_FALSE(fit_mott_distribution(std::vector<double>{1.0, 1.0, 1.0, 1.0}).valid);
  const MottFit one = fit_mott_distribution(std::vector<double>{3.0});
  EXPECT_FALSE(one.valid);
  EXPECT_EQ(one.mean_mass, 3.0);
}

// An ensemble of identical runs: the pooled fit is the one run's (the slope is the same and N0 is
// per run), and the draws do not differ, so the jackknife over the runs is zero.
TEST(MottFit, EnsembleOfIdenticalRunsIsTheRunsFitWithoutSpread) {
  const double m0 = 0.37, N0 = 40.0;
  std::vector<double> run;
  for (int k = 1; k < 40; ++k)
    run.push_back(0.5 * m0 * std::pow(std::log(N0 / k), 2));
  const std::vector<std::vector<double>> runs(4, run);
  const MottFit one = fit_mott_distribution(run);
  const MottFit ensemble = fit_mott_ensemble(runs);
  ASSERT_TRUE(ensemble.valid);
  EXPECT_EQ(ensemble.fragments, 4u * run.size());
  // Pooling four copies gives each mass four fragments at least as heavy per one of the run:
  // ln(4 k) against sqrt(m_k), the run's line moved by ln 4.
  EXPECT_NEAR(ensemble.m0 / one.m0, 1.0, 1e-12);
  EXPECT_NEAR(ensemble.N0 / one.N0, 1.0, 1e-12);
  EXPECT_EQ(ensemble.m0_error, 0.0);
  EXPECT_TRUE(ensemble.well_determined);
}

// The jackknife over the runs against its definition: the pooled fits with each run left out.
TEST(MottFit, EnsembleErrorIsTheSpreadOfTheLeaveOneRunOutFits) {
  const std::vector<std::vector<double>> runs = {{0.9, 0.4, 0.3, 0.1, 0.05, 0.02},
                                                 {0.7, 0.6, 0.2, 0.15, 0.04},
                                                 {1.2, 0.5, 0.25, 0.11, 0.09, 0.03, 0.01}};
  const MottFit fit = fit_mott_ensemble(runs);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.fragments, 18u);
  std::vector<double> refits;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<std::vector<double>> rest;
    for (std::size_t q = 0; q < runs.size(); ++q)
      if (q != r) rest.push_back(runs[q]);
    std::vector<double> pooled;
    for (const auto& run : rest)
      pooled.insert(pooled.end(), run.begin(), run.end());
    refits.push_back(fit_mott_distribution(pooled).m0);  // the pooled fit's m0 (N0 aside)
  }
  double mean = 0.0, spread = 0.0;
  for (const double m0 : refits)
    mean += m0 / 3.0;
  for (const double m0 : refits)
    spread += (m0 - mean) * (m0 - mean);
  EXPECT_NEAR(fit.m0_error, std::sqrt(2.0 / 3.0 * spread), 1e-12 * fit.m0);
  // N0 per run: the pooled fit's count divided by the three runs.
  std::vector<double> pooled;
  for (const auto& run : runs)
    pooled.insert(pooled.end(), run.begin(), run.end());
  EXPECT_NEAR(fit.N0, fit_mott_distribution(pooled).N0 / 3.0, 1e-12 * fit.N0);
}

TEST(MottFit, AnEnsembleOfOneRunHasNoErrorEstimate) {
  const std::vector<std::vector<double>> runs = {{0.9, 0.4, 0.3, 0.1, 0.05, 0.02}};
  const MottFit fit = fit_mott_ensemble(runs);
  ASSERT_TRUE(fit.valid);
  EXPECT_TRUE(std::isinf(fit.m0_error));
  EXPECT_FALSE(fit.well_determined);
}

}  // namespace
}  // namespace shard
