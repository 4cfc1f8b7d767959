// The first moment of the kernel gradient on a regular lattice (kernels/lattice_moments.hpp): the
// SPH gradient of a linear field computed here by the sum itself, particle by particle with
// Kernel::gradient on a lattice of spacing dx, is m times the exact gradient; and the cubic
// spline's m in 1D is exactly 1 at h = dx and h = 2 dx (the B-spline's partition of unity).
#include <gtest/gtest.h>

#include <cmath>

#include "shard/kernels/lattice_moments.hpp"

namespace shard {
namespace {

/// d(u)/dx at the origin of sum_j V_j (u_j - u_i) grad_i W_ij for u = 3 x + 1 on a lattice of
/// spacing dx (V_j = dx^Dim), h = eta dx.
template <int Dim>
double sph_gradient_of_a_linear_field(KernelType type, double eta, double dx) {
  const Kernel<Dim> kernel(type);
  const double h = eta * dx;
  const int reach = static_cast<int>(std::ceil(2.0 * eta)) + 1;
  const double volume = std::pow(dx, Dim);
  double gradient = 0.0;
  const int ny = Dim >= 2 ? reach : 0, nz = Dim >= 3 ? reach : 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -ny; j <= ny; ++j)
      for (int k = -nz; k <= nz; ++k) {
        Vec<Dim> x_j;
        const int index[3] = {i, j, k};
        for (int d = 0; d < Dim; ++d)
          x_j[d] = index[d] * dx;
        const Vec<Dim> x_ij = -x_j;  // x_i = 0
        const double r = x_ij.norm();
        const double u_j = 3.0 * x_j[0] + 1.0, u_i = 1.0;
        gradient += volume * (u_j - u_i) * kernel.gradient(x_ij, r, h)[0];
      }
  return gradient / 3.0;
}

TEST(LatticeMoments, AreTheSphGradientOfALinearFieldOverTheExactOne) {
  for (const KernelType type : {KernelType::cubic_spline, KernelType::wendland_c2})
    for (const double eta : {1.2, 1.3, 1.5, 2.0}) {
      EXPECT_NEAR(lattice_gradient_moment<1>(type, eta),
                  sph_gradient_of_a_linear_field<1>(type, eta, 2e-5), 1e-12);
      EXPECT_NEAR(lattice_gradient_moment<2>(type, eta),
                  sph_gradient_of_a_linear_field<2>(type, eta, 0.1), 1e-12);
      EXPECT_NEAR(lattice_gradient_moment<3>(type, eta),
                  sph_gradient_of_a_linear_field<3>(type, eta, 3.0), 1e-12);
      EXPECT_EQ(lattice_gradient_moment(2, type, eta), lattice_gradient_moment<2>(type, eta));
    }
}

TEST(LatticeMoments, TheCubicSplineIn1DIsExactAtOneAndTwoSpacings) {
  EXPECT_NEAR(lattice_gradient_moment<1>(KernelType::cubic_spline, 1.0), 1.0, 1e-14);
  EXPECT_NEAR(lattice_gradient_moment<1>(KernelType::cubic_spline, 2.0), 1.0, 1e-14);
  // ...and 2.2 % high at the usual 1.3 (the bias that made 1D waves run fast).
  EXPECT_NEAR(lattice_gradient_moment<1>(KernelType::cubic_spline, 1.3), 1.0224, 1e-4);
}

}  // namespace
}  // namespace shard
