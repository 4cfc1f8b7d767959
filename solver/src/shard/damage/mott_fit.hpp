#pragma once
// Mott's distribution of fragment masses (Mott, Proc. R. Soc. A 189, 300, 1947; Grady & Kipp, J.
// Mech. Phys. Solids 33, 399, 1985): the number of fragments heavier than m,
//   N(>m) = N0 exp(-(2 m / m0)^(1/2)),
// whose mean fragment mass is m0. Fitted by least squares of ln N(>=m_k) against sqrt(m_k) over the
// fragments (N(>=m_k) = k for the k-th heaviest, equal masses sharing their count):
// ln N = ln N0 - sqrt(2 / m0) sqrt(m).
// The fit's uncertainty is the jackknife's (Quenouille 1956; Efron & Stein 1981): m0 refitted with
// each fragment left out in turn, se^2 = (n - 1) / n sum_j (m0_(j) - mean m0_(.))^2. The points of
// a cumulative distribution are not independent, so the regression's own standard error would
// understate it; the jackknife sees how much one fragment moves the fit.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace shard {

/// A fit over fewer fragments than this is flagged as under-determined: two parameters from the
/// tail of a cumulative distribution of a handful of points (one run of a ring breaking into 3
/// pieces changed m0 six-fold between two resolutions, docs/results.md "Fragments").
inline constexpr std::size_t kMottFitMinFragments = 10;
/// A fit whose jackknife standard error of m0 exceeds this fraction of m0 is flagged too. For a
/// true Mott sample the error of m0 is about 2 / sqrt(n) of m0 (sqrt(m) is exponential), so this
/// flags fits on fewer than about 16 fragments of one run.
inline constexpr double kMottFitMaxRelativeError = 0.5;

struct MottFit {
  double m0 = 0.0;           ///< kg (per unit thickness in 2D): the fitted mean fragment mass
  double N0 = 0.0;           ///< the fitted count at m = 0
  double mean_mass = 0.0;    ///< total mass / count, the moment estimate of m0
  double correlation = 0.0;  ///< r of the regression (-1: exactly Mott)
  double m0_error = 0.0;     ///< kg: the jackknife standard error of m0 (infinite if a refit fails)
  std::size_t fragments = 0;
  bool valid = false;  ///< at least 3 fragments of two or more masses and a falling N(>m)
  /// Valid, over at least kMottFitMinFragments fragments, and m0_error at most
  /// kMottFitMaxRelativeError m0; otherwise the report flags the fit.
  bool well_determined = false;
};

namespace detail {
/// Slope and intercept of ln N(>=m_k) against sqrt(m_k) over the masses `m` (heaviest first)
/// without the one at `skip` (none when skip >= m.size()); false when the fit is undefined. Equal
/// masses share their count N(>=m), the number of fragments at least as heavy.
inline bool fit_mott_line(const std::vector<double>& m, std::size_t skip, double& slope,
                          double& intercept, double& correlation) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  std::size_t rank = 0;  // points so far
  for (std::size_t i = 0; i < m.size();) {
    std::size_t j = i;
    while (j < m.size() && m[j] == m[i])
      ++j;
    const std::size_t at_least = j - (skip < j ? 1 : 0);  // fragments at least as heavy as m_i
    for (std::size_t k = i; k < j; ++k) {
      if (k == skip) continue;
      ++rank;
      const double x = std::sqrt(m[k]), y = std::log(static_cast<double>(at_least));
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
    }
    i = j;
  }
  const double n = static_cast<double>(rank);
  if (rank < 3) return false;
  const double cxx = sxx - sx * sx / n, cxy = sxy - sx * sy / n, cyy = syy - sy * sy / n;
  if (!(cxx > 0.0)) return false;
  slope = cxy / cxx;
  if (!(slope < 0.0)) return false;
  intercept = (sy - slope * sx) / n;
  correlation = cxy / std::sqrt(cxx * cyy);
  return true;
}
}  // namespace detail

namespace detail {
/// The fit without its error: sorted copies, mean mass, line through the points.
inline MottFit fit_mott_points(std::vector<double> m) {
  MottFit fit;
  std::sort(m.begin(), m.end(), std::greater<>());
  fit.fragments = m.size();
  if (m.empty()) return fit;
  double total = 0.0;
  for (const double mass : m)
    total += mass;
  fit.mean_mass = total / static_cast<double>(m.size());
  if (m.size() < 3 || m.front() == m.back()) return fit;
  double slope = 0, intercept = 0;
  if (!fit_mott_line(m, m.size(), slope, intercept, fit.correlation)) return fit;
  fit.m0 = 2.0 / (slope * slope);
  fit.N0 = std::exp(intercept);
  fit.valid = true;
  return fit;
}

/// The jackknife standard error of the estimates: sqrt((n - 1) / n sum (x_j - mean x)^2).
inline double jackknife_error(const std::vector<double>& estimates) {
  const double n = static_cast<double>(estimates.size());
  double mean = 0.0, spread = 0.0;
  for (const double value : estimates)
    mean += value / n;
  for (const double value : estimates)
    spread += (value - mean) * (value - mean);
  return std::sqrt((n - 1.0) / n * spread);
}

inline void flag_under_determined(MottFit& fit) {
  fit.well_determined =
      fit.fragments >= kMottFitMinFragments && fit.m0_error <= kMottFitMaxRelativeError * fit.m0;
}
}  // namespace detail

inline MottFit fit_mott_distribution(std::span<const double> masses) {
  std::vector<double> m(masses.begin(), masses.end());
  MottFit fit = detail::fit_mott_points(m);
  if (!fit.valid) return fit;
  std::sort(m.begin(), m.end(), std::greater<>());
  // The jackknife over the fragments (O(n^2): a few ms for a thousand fragments).
  std::vector<double> refits;
  refits.reserve(m.size());
  for (std::size_t j = 0; j < m.size(); ++j) {
    double s = 0, b = 0, r = 0;
    if (!detail::fit_mott_line(m, j, s, b, r)) {
      fit.m0_error = std::numeric_limits<double>::infinity();
      return fit;
    }
    refits.push_back(2.0 / (s * s));
  }
  fit.m0_error = detail::jackknife_error(refits);
  detail::flag_under_determined(fit);
  return fit;
}

/// The fit of an ensemble of runs (draws of a random-flaw model): the fragments of every run
/// pooled, N(>m) per run (N0 is the pooled count's divided by the runs, m0 the pooled fit's), and
/// the jackknife over the runs (each run left out in turn), which measures how much the fit varies
/// from draw to draw. An ensemble of one run has an infinite error.
inline MottFit fit_mott_ensemble(std::span<const std::vector<double>> runs) {
  std::vector<double> pooled;
  for (const auto& run : runs)
    pooled.insert(pooled.end(), run.begin(), run.end());
  MottFit fit = detail::fit_mott_points(pooled);
  if (!fit.valid) return fit;
  fit.N0 /= static_cast<double>(runs.size());
  fit.m0_error = std::numeric_limits<double>::infinity();
  if (runs.size() < 2) return fit;
  std::vector<double> refits;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<double> rest;
    for (std::size_t q = 0; q < runs.size(); ++q)
      if (q != r) rest.insert(rest.end(), runs[q].begin(), runs[q].end());
    const MottFit refit = detail::fit_mott_points(std::move(rest));
    if (!refit.valid) return fit;
    refits.push_back(refit.m0);
  }
  fit.m0_error = detail::jackknife_error(refits);
  detail::flag_under_determined(fit);
  return fit;
}

}  // namespace shard
