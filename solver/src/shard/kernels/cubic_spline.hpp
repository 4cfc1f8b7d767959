#pragma once
// Cubic B-spline kernel (Monaghan & Lattanzio 1985, Astron. Astrophys. 149:135, eq. 21):
//   W(q, h) = sigma_d / h^d * { 1 - 3/2 q^2 + 3/4 q^3   0 <= q < 1
//                               1/4 (2 - q)^3           1 <= q < 2
//                               0                       q >= 2 },   q = r / h,
// with sigma_1 = 2/3, sigma_2 = 10 / (7 pi), sigma_3 = 1 / pi, so that the integral of W is 1.

#include <numbers>

namespace shard {

struct CubicSpline {
  static constexpr double support = 2.0;  ///< kappa: W vanishes for r >= kappa h

  /// sigma_d of eq. 21.
  static constexpr double normalisation(int dim) {
    return dim == 1   ? 2.0 / 3.0
           : dim == 2 ? 10.0 / (7.0 * std::numbers::pi)
                      : 1.0 / std::numbers::pi;
  }
  /// The dimensionless shape f(q), W = sigma_d f(q) / h^d.
  static constexpr double shape(double q) {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }
  /// df/dq.
  static constexpr double shape_derivative(double q) {
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }
};

}  // namespace shard
