#pragma once
// The first moment of a kernel's gradient on a regular lattice: the SPH gradient of a linear
// field, sum_j V_j (u_j - u_i) grad_i W_ij with u = x, is m times the exact one, with
//   m = - sum_{j != i} V_j (x_j - x_i)_0^2 / r_ij dW/dr (r_ij, h)
// at the lattice's interior (Monaghan 2005, Rep. Prog. Phys. 68, 1703, section 2; docs/solver.md,
// "Smoothing length"). An uncorrected formulation's stress divergence and velocity gradient are
// both scaled by m, so its waves run m times too fast; corrected gradients (CNSPH, total
// Lagrangian SPH) make m = 1 by construction. m oscillates about 1 with h / dx and is exactly 1
// for the cubic spline in 1D at h = dx and h = 2 dx.

#include <cmath>

#include "shard/kernels/kernel.hpp"

namespace shard {

/// m of the kernel on a unit lattice (V_j = 1) at h = h_over_dx, for the particle at the origin.
template <int Dim>
double lattice_gradient_moment(KernelType type, double h_over_dx) {
  const Kernel<Dim> kernel(type);
  const int reach = static_cast<int>(std::ceil(Kernel<Dim>::support() * h_over_dx));
  double m = 0.0;
  const int ny = Dim >= 2 ? reach : 0, nz = Dim >= 3 ? reach : 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -ny; j <= ny; ++j)
      for (int k = -nz; k <= nz; ++k) {
        const double r = std::sqrt(static_cast<double>(i * i + j * j + k * k));
        if (r == 0.0) continue;
        m -= static_cast<double>(i * i) / r * kernel.derivative(r, h_over_dx);
      }
  return m;
}

/// lattice_gradient_moment for a dimension known at run time (1, 2 or 3).
inline double lattice_gradient_moment(int dimension, KernelType type, double h_over_dx) {
  switch (dimension) {
    case 1:
      return lattice_gradient_moment<1>(type, h_over_dx);
    case 2:
      return lattice_gradient_moment<2>(type, h_over_dx);
    default:
      return lattice_gradient_moment<3>(type, h_over_dx);
  }
}

}  // namespace shard
