#pragma once
// Pair terms of conventional SPH in the form of Libersky et al. 1993 (J. Comput. Phys. 109:67,
// eqs. 9-11) as written in the reference presentation ("Comparison", Conv. SPH), for particle i
// and neighbour j, with x_ij = x_i - x_j, v_ij = v_i - v_j, grad W_ij = grad_i W(x_ij, h_ij):
//   continuity  drho_i/dt = rho_i sum_j (m_j / rho_j) v_ij . grad W_ij
//   momentum    dv_i/dt   = sum_j m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) . grad W_ij
//   energy      de_i/dt   = -(sigma_i / rho_i^2) : sum_j m_j v_ij (x) grad W_ij
// Each function returns the j-th summand; the loop that sums them is generic.

#include "shard/core/tensor_types.hpp"

namespace shard::standard_sph {

/// (m_j / rho_j) v_ij . grad W_ij: multiply the sum by rho_i.
template <int Dim>
inline double continuity_term(double m_j, double rho_j, const Vec<Dim>& v_ij,
                              const Vec<Dim>& dW_ij) {
  return m_j / rho_j * v_ij.dot(dW_ij);
}

/// m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) . grad W_ij, given the two stress ratios.
template <int Dim>
inline Vec<Dim> momentum_term(double m_j, const Mat<Dim>& sigma_rho2_i,
                              const Mat<Dim>& sigma_rho2_j, const Vec<Dim>& dW_ij) {
  return m_j * ((sigma_rho2_i + sigma_rho2_j) * dW_ij);
}

/// m_j v_ij (x) grad W_ij: contract the sum with -sigma_i / rho_i^2.
template <int Dim>
inline Mat<Dim> energy_term(double m_j, const Vec<Dim>& v_ij, const Vec<Dim>& dW_ij) {
  return m_j * (v_ij * dW_ij.transpose());
}

}  // namespace shard::standard_sph
