#include "support/shock_tube_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shard::testing {

namespace {

void require_same_size(std::span<const double> x, std::span<const double> values,
                       const char* what) {
  if (x.size() != values.size())
    throw std::invalid_argument(std::string(what) + ": x and values differ in size");
}

/// Indices of the particles with x_from <= x <= x_to, ordered by x.
std::vector<std::size_t> sorted_in_window(std::span<const double> x, double x_from, double x_to) {
  std::vector<std::size_t> order;
  order.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= x_from && x[i] <= x_to) order.push_back(i);
  std::ranges::stable_sort(order, {}, [&](std::size_t i) { return x[i]; });
  return order;
}

/// Crossing of `level` between sorted particles a and b, if their values bracket it.
std::optional<double> crossing_between(double x_a, double v_a, double x_b, double v_b,
                                       double level) {
  const double d_a = v_a - level;
  const double d_b = v_b - level;
  if (d_a == 0.0) return x_a;
  if (d_b == 0.0) return x_b;
  if ((d_a < 0.0) == (d_b < 0.0)) return std::nullopt;
  return x_a + (level - v_a) / (v_b - v_a) * (x_b - x_a);
}

/// All crossings of `level`, left to right.
std::vector<double> all_crossings(std::span<const double> x, std::span<const double> values,
                                  double level, double x_from, double x_to) {
  const std::vector<std::size_t> order = sorted_in_window(x, x_from, x_to);
  std::vector<double> crossings;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::size_t a = order[k];
    const std::size_t b = order[k + 1];
    if (auto x_c = crossing_between(x[a], values[a], x[b], values[b], level))
      if (crossings.empty() || crossings.back() != *x_c) crossings.push_back(*x_c);
  }
  return crossings;
}

}  // namespace

double l1_density_error(std::span<const double> x, std::span<const double> rho,
                        const ExactRiemannSolution& exact, double t, double x_min, double x_max) {
  require_same_size(x, rho, "l1_density_error");
  double sum = 0.0;
  std::size_t M = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= x_min && x[i] <= x_max)) continue;
    sum += std::abs(rho[i] - exact.sample(x[i], t).rho);
    ++M;
  }
  if (M == 0) throw std::invalid_argument("l1_density_error: no particle in the window");
  return sum / static_cast<double>(M);
}

PlateauMeasure plateau_value(std::span<const double> x, std::span<const double> values,
                             double x_from, double x_to) {
  require_same_size(x, values, "plateau_value");
  std::vector<double> inside;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= x_from && x[i] <= x_to) inside.push_back(values[i]);
  if (inside.empty()) throw std::invalid_argument("plateau_value: no particle in the window");
  std::ranges::sort(inside);
  const std::size_t n = inside.size();
  const double median = n % 2 == 1 ? inside[n / 2] : 0.5 * (inside[n / 2 - 1] + inside[n / 2]);
  return {median, inside.front(), inside.back(), n};
}

double level_crossing(std::span<const double> x, std::span<const double> values, double level,
                      SearchFrom from, double x_from, double x_to) {
  require_same_size(x, values, "level_crossing");
  const std::vector<std::size_t> order = sorted_in_window(x, x_from, x_to);
  const std::size_t pairs = order.size() < 2 ? 0 : order.size() - 1;
  for (std::size_t step = 0; step < pairs; ++step) {
    const std::size_t k = from == SearchFrom::left ? step : pairs - 1 - step;
    const std::size_t a = order[k];
    const std::size_t b = order[k + 1];
    // Walking from the right, a particle exactly at the level belongs to the pair met first.
    const std::optional<double> x_c =
        from == SearchFrom::left ? crossing_between(x[a], values[a], x[b], values[b], level)
                                 : crossing_between(x[b], values[b], x[a], values[a], level);
    if (x_c) return *x_c;
  }
  throw std::runtime_error("level_crossing: the profile does not cross the level");
}

double shock_position(std::span<const double> x, std::span<const double> values, double pre,
                      double post, SearchFrom from) {
  return level_crossing(x, values, 0.5 * (pre + post), from);
}

double contact_position(std::span<const double> x, std::span<const double> rho,
                        double rho_left_star, double rho_right_star, double x_from, double x_to) {
  require_same_size(x, rho, "contact_position");
  const std::vector<double> crossings =
      all_crossings(x, rho, 0.5 * (rho_left_star + rho_right_star), x_from, x_to);
  if (crossings.empty())
    throw std::runtime_error("contact_position: the density does not cross the mid value");
  return 0.5 * (crossings.front() + crossings.back());
}

double observed_order(std::span<const double> spacings, std::span<const double> errors) {
  if (spacings.size() != errors.size())
    throw std::invalid_argument("observed_order: spacings and errors differ in size");
  const std::size_t n = errors.size();
  if (n < 2) throw std::invalid_argument("observed_order: needs at least two resolutions");
  std::vector<double> log_h(n);
  std::vector<double> log_e(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!(spacings[k] > 0.0 && errors[k] > 0.0))
      throw std::invalid_argument("observed_order: spacings and errors must be positive");
    log_h[k] = std::log(spacings[k]);
    log_e[k] = std::log(errors[k]);
  }
  const double mean_h = std::accumulate(log_h.begin(), log_h.end(), 0.0) / static_cast<double>(n);
  const double mean_e = std::accumulate(log_e.begin(), log_e.end(), 0.0) / static_cast<double>(n);
  double s_he = 0.0;
  double s_hh = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    s_he += (log_h[k] - mean_h) * (log_e[k] - mean_e);
    s_hh += (log_h[k] - mean_h) * (log_h[k] - mean_h);
  }
  if (s_hh == 0.0) throw std::invalid_argument("observed_order: the spacings are all equal");
  return s_he / s_hh;
}

double observed_order(std::span<const double> errors) {
  std::vector<double> spacings(errors.size());
  for (std::size_t k = 0; k < spacings.size(); ++k)
    spacings[k] = std::ldexp(1.0, -int(k));
  return observed_order(spacings, errors);
}

}  // namespace shard::testing
