#pragma once
// Mott's distribution of fragment masses (Mott, Proc. R. Soc. A 189, 300, 1947; Grady & Kipp, J.
// Mech. Phys. Solids 33, 399, 1985): the number of fragments heavier than m,
//   N(>m) = N0 exp(-(2 m / m0)^(1/2)),
// whose mean fragment mass is m0 (the form). Fitted by least squares of ln N(>=m_k) against
// sqrt(m_k) over the fragments, k = 1 for the heaviest: ln N = ln N0 - sqrt(2 / m0) sqrt(m).
// The fit's uncertainty is the jackknife's (Quenouille 1956; Efron & Stein 1981): m0 refitted with
// each fragment left out in turn, se^2 = (n - 1) / n sum_j (m0_(j) - mean m0_(.))^2. The points of a
// cumulative distribution are not independent, so the regression's own standard error would
// understate it; the jackknife sees how much one fragment moves the fit.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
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
/// Slope and intercept of ln k against sqrt(m_k) over the masses `m` (heaviest first) without the
/// one at `skip` (none when skip >= m.size()); false when the fit is undefined.
inline bool fit_mott_line(const std::vector<double>& m, std::size_t skip, double& slope,
                          double& intercept, double& correlation) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  std::size_t rank = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (k == skip) continue;
    ++rank;  // the fragments at least as heavy, this one included
    const double x = std::sqrt(m[k]), y = std::log(static_cast<double>(rank));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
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

inline MottFit fit_mott_distribution(std::span<const double> masses) {
  MottFit fit;
  std::vector<double> m(masses.begin(), masses.end());
  std::sort(m.begin(), m.end(), std::greater<>());
  fit.fragments = m.size();
  if (m.empty()) return fit;
  double total = 0.0;
  for (const double mass : m)
    total += mass;
  fit.mean_mass = total / static_cast<double>(m.size());
  if (m.size() < 3 || m.front() == m.back()) return fit;
  double slope = 0, intercept = 0;
  if (!detail::fit_mott_line(m, m.size(), slope, intercept, fit.correlation)) return fit;
  fit.m0 = 2.0 / (slope * slope);
  fit.N0 = std::exp(intercept);
  fit.valid = true;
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
  double mean = 0.0;
  for (const double value : refits)
    mean += value;
  mean /= static_cast<double>(refits.size());
  double spread = 0.0;
  for (const double value : refits)
    spread += (value - mean) * (value - mean);
  const double n = static_cast<double>(refits.size());
  fit.m0_error = std::sqrt((n - 1.0) / n * spread);
  fit.well_determined =
      fit.fragments >= kMottFitMinFragments && fit.m0_error <= kMottFitMaxRelativeError * fit.m0;
  return fit;
}

}  // namespace shard
