#pragma once
// Measurements a shock-tube verification test makes on a particle profile (docs/validation.md,
// section B): L1 density error against the exact solution, plateau values, shock and
// contact positions, and the observed order of convergence. Inputs are plain arrays, one entry per
// particle, in any order.

#include <cstddef>
#include <limits>
#include <span>

#include "support/exact_riemann.hpp"

namespace shard::testing {

/// Mean absolute density error over the particles inside a window,
///   L1 = (1 / M) sum_{i : x_min <= x_i <= x_max} |rho_i - rho_exact(x_i, t)|,
/// where M is the number of those particles. It is a per-particle mean, not a volume integral: for
/// equal-mass particles it weights the low-density side by fewer samples. Throws
/// std::invalid_argument when x and rho differ in size or no particle lies in the window.
double l1_density_error(std::span<const double> x, std::span<const double> rho,
                        const ExactRiemannSolution& exact, double t, double x_min, double x_max);

/// Summary of the values of the particles inside a window.
struct PlateauMeasure {
  double median;      ///< median (mean of the two middle values for an even count)
  double min;         ///< smallest value
  double max;         ///< largest value
  std::size_t count;  ///< particles in the window
};

/// Median, minimum and maximum of values[i] over the particles with x_from <= x[i] <= x_to.
/// Throws std::invalid_argument when the sizes differ or no particle lies in the window.
PlateauMeasure plateau_value(std::span<const double> x, std::span<const double> values,
                             double x_from, double x_to);

/// Which end of the profile a crossing search starts from.
enum class SearchFrom { right, left };

/// Position where the profile, ordered by x, first crosses `level` when walked from the given
/// end, by linear interpolation between the two consecutive particles that bracket it (a particle
/// exactly at the level gives its own x). Only particles with x_from <= x <= x_to take part.
/// Throws std::invalid_argument on size mismatch and std::runtime_error when there is no crossing.
double level_crossing(std::span<const double> x, std::span<const double> values, double level,
                      SearchFrom from = SearchFrom::right,
                      double x_from = -std::numeric_limits<double>::infinity(),
                      double x_to = std::numeric_limits<double>::infinity());

/// Shock position: the crossing of the mid value (pre + post) / 2 between the pre-shock state
/// (ahead of the shock) and the post-shock state, searched from the right for a right-moving
/// shock (from = SearchFrom::left for a left-moving one). Works with density or pressure.
double shock_position(std::span<const double> x, std::span<const double> values, double pre,
                      double post, SearchFrom from = SearchFrom::right);

/// Contact position: the crossing of the mid density (rho*L + rho*R) / 2. All crossings of that
/// level inside [x_from, x_to] are found and the midpoint of the leftmost and rightmost is
/// returned, so that small wiggles at the contact do not bias the answer to one side; restrict the
/// window so that it excludes the other waves when they also cross the level. Throws
/// std::runtime_error when there is no crossing.
double contact_position(std::span<const double> x, std::span<const double> rho,
                        double rho_left_star, double rho_right_star,
                        double x_from = -std::numeric_limits<double>::infinity(),
                        double x_to = std::numeric_limits<double>::infinity());

/// Observed order of convergence: the least-squares slope of log(error) against log(spacing),
/// positive when the error falls with the spacing. Throws std::invalid_argument for fewer than two
/// points, a size mismatch, or non-positive errors or spacings.
double observed_order(std::span<const double> spacings, std::span<const double> errors);

/// Observed order for errors at resolutions N, 2N, 4N, ... (the spacing halves from one to the
/// next): the slope above with spacing_k = 2^-k. For errors 1, 0.5, 0.25 it is 1.
double observed_order(std::span<const double> errors);

}  // namespace shard::testing
