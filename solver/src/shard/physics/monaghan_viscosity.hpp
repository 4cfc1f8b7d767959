#pragma once
// Monaghan's pairwise artificial viscosity (Monaghan & Gingold 1983, J. Comput. Phys. 52:374;
// Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543, eq. 4.2):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij   if v_ij . x_ij < 0, else 0,
//   mu_ij = h_ij v_ij . x_ij / (r_ij^2 + eps h_ij^2),  eps = 0.01,
// with c_ij, rho_ij, h_ij the pair means. It enters the momentum equation as
// -m_j Pi_ij grad_i W_ij and the energy equation as 1/2 m_j Pi_ij v_ij . grad_i W_ij.

namespace shard {

struct MonaghanViscosity {
  double alpha = 1.0;
  double beta = 2.0;
  static constexpr double eps = 0.01;

  /// Pi_ij from v_ij . x_ij, r_ij^2 and the pair means of h, c and rho.
  double pi(double vx, double r2, double h_ij, double c_ij, double rho_ij) const {
    if (vx >= 0.0) return 0.0;
    const double mu = h_ij * vx / (r2 + eps * h_ij * h_ij);
    return (-alpha * c_ij * mu + beta * mu * mu) / rho_ij;
  }
};

}  // namespace shard
