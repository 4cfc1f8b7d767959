#pragma once
// Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4:389; normalisations as in Dehnen & Aly
// 2012, MNRAS 425:1068, table 1), written with support 2h:
//   1D: W = 5 / (8 h)       (1 - q/2)^3 (1 + 3q/2)
//   2D: W = 7 / (4 pi h^2)  (1 - q/2)^4 (1 + 2q)
//   3D: W = 21 / (16 pi h^3)(1 - q/2)^4 (1 + 2q),      q = r / h < 2.
// The 1D form is the C2 function of the 1D family (psi_{1,1}); 2D and 3D share psi_{3,1}.

#include <numbers>

namespace shard {

struct WendlandC2 {
  static constexpr double support = 2.0;

  static constexpr double normalisation(int dim) {
    return dim == 1   ? 5.0 / 8.0
           : dim == 2 ? 7.0 / (4.0 * std::numbers::pi)
                      : 21.0 / (16.0 * std::numbers::pi);
  }
  static constexpr double shape(double q, int dim) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if (dim == 1) return t * t * t * (1.0 + 1.5 * q);
    return t * t * t * t * (1.0 + 2.0 * q);
  }
  static constexpr double shape_derivative(double q, int dim) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    // d/dq [t^3 (1 + 1.5 q)] = -1.5 t^2 (1 + 1.5 q) + 1.5 t^3 = -3 q t^2 (1D)
    if (dim == 1) return -3.0 * q * t * t;
    // d/dq [t^4 (1 + 2 q)] = -2 t^3 (1 + 2 q) + 2 t^4 = -5 q t^3
    return -5.0 * q * t * t * t;
  }
};

}  // namespace shard
