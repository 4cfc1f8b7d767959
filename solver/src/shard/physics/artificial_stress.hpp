#pragma once
// Monaghan's artificial stress against the tensile instability of conventional SPH (Monaghan 2000,
// J. Comput. Phys. 159:290; Gray, Monaghan & Swift 2001, CMAME 190:6641, eqs. 4.6-4.9):
//   R_i = Q diag(R'_aa) Q^T,  R'_aa = -epsilon sigma'_aa / rho_i^2 if sigma'_aa > 0, else 0,
// where sigma' are the principal stresses of particle i (sigma_i = Q diag(sigma') Q^T): a
// repulsion only in the directions that are in tension. It enters the momentum equation as
//   dv_i/dt += sum_j m_j f_ij^n (R_i + R_j) . grad W_ij,   f_ij = W(r_ij, h_ij) / W(dp, h_ij),
// with dp the mean particle spacing (h / eta), and, so that total energy stays exactly
// conserved, the energy equation as -1/2 sum_j m_j f_ij^n v_ij . (R_i + R_j) grad W_ij.
// Gray et al. use epsilon = 0.3 and n = 4.

#include <Eigen/Eigenvalues>
#include <cmath>

#include "shard/core/tensor_types.hpp"

namespace shard {

struct ArtificialStress {
  bool enabled = false;
  double epsilon = 0.3;               ///< strength of the repulsion
  double exponent = 4.0;              ///< n
  double spacing_over_h = 1.0 / 1.3;  ///< dp / h, i.e. 1 / eta

  /// R_i from the Cauchy stress sigma (Pa) and density rho (kg/m^3); units Pa m^6/kg^2.
  template <int Dim>
  Mat<Dim> particle_term(const Mat<Dim>& sigma, double rho) const {
    const Eigen::SelfAdjointEigenSolver<Mat<Dim>> principal(sigma);
    Vec<Dim> r = Vec<Dim>::Zero();
    for (int a = 0; a < Dim; ++a) {
      const double s = principal.eigenvalues()[a];
      if (s > 0.0) r[a] = -epsilon * s / (rho * rho);
    }
    const Mat<Dim>& Q = principal.eigenvectors();
    return Q * r.asDiagonal() * Q.transpose();
  }

  /// f_ij^n from W(r_ij, h_ij) and W(dp, h_ij).
  static double pair_factor(double W_r, double W_dp, double n) {
    return W_dp > 0.0 ? std::pow(W_r / W_dp, n) : 0.0;
  }
};

}  // namespace shard
