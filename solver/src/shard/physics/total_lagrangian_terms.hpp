#pragma once
// Bond terms of total Lagrangian SPH (formulations/total_lagrangian.hpp), for particle i and bond
// neighbour j, with x_ij = x_i - x_j, v_ij = v_i - v_j, X_ij = X_i - X_j (reference positions),
// r_ij = |x_ij|, e_ij = x_ij / r_ij and the bond's damage weight w = 1 - D_ij:
//   stress      m_i a_i  = V0_i sum_j w V0_j (P_i B_i + P_j B_j) grad0 W_ij
//   viscosity   a_i     -= sum_j m_j Pi_ij grad W_ij, de_i/dt += 1/2 sum_j m_j Pi_ij v_ij . grad
//   W_ij
//               (Monaghan 1992)
//   hourglass   m_i a_i += sum_j f_ij, de_i/dt -= 1/2 sum_j f_ij . v_ij / m_i (Ganzenmueller 2015)
// Each function returns the j-th summand (or a part of it); the loop over the bonds sums them.

#include <algorithm>
#include <cmath>
#include <limits>

#include "shard/core/tensor_types.hpp"

namespace shard::total_lagrangian {

/// w V0_j grad0 W_ij: summed, it multiplies P_i B_i; times P_j B_j, the neighbours' share.
template <int Dim>
inline Vec<Dim> stress_term(double w, double V0_j, const Vec<Dim>& dW0_ij) {
  return (w * V0_j) * dW0_ij;
}

/// Monaghan's viscous force per unit mass of i, m_j Pi_ij grad W_ij (subtracted), and its
/// heating 1/2 m_j Pi_ij v_ij . grad W_ij.
template <int Dim>
struct ViscousTerm {
  Vec<Dim> force;
  double heating;
};

template <int Dim>
inline ViscousTerm<Dim> viscous_term(double m_j, double pi_ij, const Vec<Dim>& v_ij,
                                     const Vec<Dim>& dW_ij) {
  return {(m_j * pi_ij) * dW_ij, 0.5 * m_j * pi_ij * v_ij.dot(dW_ij)};
}

/// The hourglass error of the bond, summed over its regular ends and projected on e_ij: with the
/// elastic spring, (F_i + F_j) X_ij . e_ij - ends r_ij; in plastic flow, its rate (Fdot_i +
/// Fdot_j) X_ij . e_ij - ends v_ij . e_ij. `predicted`: (G_i + G_j) X_ij over the regular ends
/// (G = F or Fdot); `actual`: r_ij or v_ij . e_ij.
template <int Dim>
inline double hourglass_error(const Vec<Dim>& predicted, const Vec<Dim>& e_ij, double ends,
                              double actual) {
  return predicted.dot(e_ij) - ends * actual;
}

/// The elastic spring's modulus, the mean of rho c^2 (Pa).
inline double hourglass_spring_modulus(double M_i, double M_j) {
  return 0.5 * (M_i + M_j);
}

/// The damper's modulus in plastic flow: the mean impedance rho c times the mean h (Pa s/m m).
inline double hourglass_damper_modulus(double Z_i, double Z_j, double h_i, double h_j) {
  return 0.25 * (Z_i + Z_j) * (h_i + h_j);
}

/// f_ij = coefficient delta_sum / 2 e_ij, coefficient = w alpha M_ij omega_ij (the bond's
/// hourglass weight).
template <int Dim>
inline Vec<Dim> hourglass_force(double coefficient, double delta_sum, const Vec<Dim>& e_ij) {
  return (coefficient * 0.5 * delta_sum) * e_ij;
}

/// The control's own stability limit for particle i ("Time step"): half of leapfrog's for the
/// spring (sum of the elastic bonds' |df/d delta|, N/m) and for the damper (of the flowing
/// bonds' |df/d ddelta|, N s/m), each of whose rates Gershgorin's bound doubles for two bonded
/// particles moving against each other; infinite without either.
inline double hourglass_time_step(double spring_stiffness, double damping, double m_i) {
  const double omega2 = spring_stiffness / m_i, gamma = damping / m_i;
  double dt = std::numeric_limits<double>::infinity();
  if (omega2 > 0.0) dt = 1.0 / std::sqrt(2.0 * omega2);
  if (gamma > 0.0) dt = std::min(dt, 0.5 / gamma);
  return dt;
}

}  // namespace shard::total_lagrangian
