#pragma once
// Bond terms of total Lagrangian SPH (formulations/total_lagrangian.hpp), for particle i and bond
// neighbour j, with x_ij = x_i - x_j, v_ij = v_i - v_j, X_ij = X_i - X_j (reference positions),
// r_ij = |x_ij|, e_ij = x_ij / r_ij and the bond's damage weight w = 1 - D_ij:
//   stress      m_i a_i  = V0_i sum_j w V0_j (P_i B_i + P_j B_j) grad0 W_ij  (Bonet & Lok 1999,
//               CMAME 180:97, section 4)
//   viscosity   a_i     -= sum_j m_j Pi_ij grad W_ij,
//               de_i/dt += 1/2 sum_j m_j Pi_ij v_ij . grad W_ij  (Monaghan 1992, eq. 4.2)
//   hourglass   m_i a_i += sum_j f_ij, de_i/dt -= 1/2 sum_j f_ij . v_ij / m_i  (Ganzenmueller
//               2015, CMAME 286:87, section 3; in plastic flow its viscous form)
// Each function returns the j-th summand (or a part of it) and BondSums adds them up, so that the
// loop over the bonds (TotalLagrangianSph::forces) reads as the sum of these terms. They are inline
// (the loop is hot; the compiler inlines every one of them). A run's results depend on the order
// of their floating-point operations to the last bit: a change of that order is a change of
// results, not a refactoring.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "shard/core/tensor_types.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/particles/particles.hpp"
#include "shard/physics/monaghan_viscosity.hpp"

namespace shard::total_lagrangian {

/// The bond in the current configuration, which the viscosity and the hourglass control share:
/// x_ij, r_ij^2, r_ij, 1 / r_ij (0 for coincident particles), v_ij and v_ij . x_ij.
template <int Dim>
struct CurrentBond {
  Vec<Dim> x_ij;
  double r2;
  double r;
  double inv_r;
  Vec<Dim> v_ij;
  double v_dot_x;
};

/// The CurrentBond of x_ij and v_ij.
template <int Dim>
inline CurrentBond<Dim> current_bond(const Vec<Dim>& x_ij, const Vec<Dim>& v_ij) {
  CurrentBond<Dim> bond;
  bond.x_ij = x_ij;
  bond.r2 = x_ij.squaredNorm();
  bond.r = std::sqrt(bond.r2);
  bond.inv_r = bond.r2 > 0.0 ? 1.0 / bond.r : 0.0;
  bond.v_ij = v_ij;
  bond.v_dot_x = v_ij.dot(x_ij);
  return bond;
}

/// w V0_j grad0 W_ij: summed, it multiplies P_i B_i; times P_j B_j, the neighbours' share (Bonet
/// & Lok 1999, section 4: sum_j V0_i V0_j (P_i G_ij - P_j G_ji), G_ij = B_i grad0 W_ij).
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

/// Monaghan's viscosity over the bond (Monaghan 1992, eq. 4.2; physics/monaghan_viscosity.hpp) in
/// the current configuration, with the pair means h_ij, c_ij, rho_ij and the current kernel
/// gradient grad W_ij = dW/dr(r_ij, h_ij) x_ij / r_ij, as in standard SPH: central, so it
/// conserves both momenta, and its heating balances its work. j is the real particle whose state
/// the neighbour has (itself, or an image's source); the bond carries the image's x_ij and v_ij.
/// For an approaching pair, v_ij . x_ij < 0 (Pi_ij = 0 otherwise).
template <int Dim>
inline ViscousTerm<Dim> monaghan_viscous_term(const MonaghanViscosity& av,
                                              const Kernel<Dim>& kernel,
                                              const CurrentBond<Dim>& bond, const Particles<Dim>& p,
                                              std::size_t i, std::size_t j) {
  const double h_ij = 0.5 * (p.h[i] + p.h[j]);
  const double pi_ij =
      av.pi(bond.v_dot_x, bond.r2, h_ij, 0.5 * (p.c[i] + p.c[j]), 0.5 * (p.rho[i] + p.rho[j]));
  const Vec<Dim> dW_ij = (kernel.derivative(bond.r, h_ij) * bond.inv_r) * bond.x_ij;
  const double m_j = p.m[j];
  return {(m_j * pi_ij) * dW_ij, 0.5 * m_j * pi_ij * bond.v_ij.dot(dW_ij)};
}

/// rho c^2, the longitudinal modulus of a particle (K + 4G/3 for an elastic solid, c being the
/// longitudinal signal speed) [Pa]: the hourglass spring's stiffness.
inline double longitudinal_modulus(double rho, double c) {
  return rho * c * c;
}

/// rho c, the impedance of a particle [Pa s/m]: the hourglass damper's in plastic flow.
inline double impedance(double rho, double c) {
  return rho * c;
}

/// The elastic spring's modulus, the mean of rho c^2 (Pa).
inline double hourglass_spring_modulus(double M_i, double M_j) {
  return 0.5 * (M_i + M_j);
}

/// The damper's modulus in plastic flow: the mean impedance rho c times the mean h (Pa s/m m).
inline double hourglass_damper_modulus(double Z_i, double Z_j, double h_i, double h_j) {
  return 0.25 * (Z_i + Z_j) * (h_i + h_j);
}

/// What the spring and the damper of one bond share: the current bond's direction e_ij, r_ij and
/// v_ij; the reference bond X_ij; which ends are regular (a particle whose B is singular predicts
/// no bond); and the factors of the bond's coefficient w alpha M_ij omega_ij but the modulus: the
/// damage weight times the control's alpha, and the hourglass weight omega_ij = V0_i V0_j W0_ij /
/// |X_ij|^2.
template <int Dim>
struct HourglassBond {
  Vec<Dim> e_ij;
  double r;
  Vec<Dim> v_ij;
  Vec<Dim> X_ij;
  bool regular_i;
  bool regular_j;
  double w_alpha;
  double omega_ij;
};

/// The HourglassBond of a bond of nonzero current length, from the reference positions X_i, X_j.
template <int Dim>
inline HourglassBond<Dim> hourglass_bond(const CurrentBond<Dim>& bond, const Vec<Dim>& X_i,
                                         const Vec<Dim>& X_j, bool regular_i, bool regular_j,
                                         double w, double alpha, double omega_ij) {
  return {bond.inv_r * bond.x_ij,
          bond.r,
          bond.v_ij,
          X_i - X_j,
          regular_i,
          regular_j,
          w * alpha,
          omega_ij};
}

/// The hourglass force on i, f_ij, and the bond's coefficient w alpha M_ij omega_ij: the spring's
/// stiffness |df_ij / d delta| [N/m], or the damper's |df_ij / d ddelta| [N s/m].
template <int Dim>
struct HourglassTerm {
  Vec<Dim> force;
  double coefficient;
};

/// (G_i + G_j) X_ij over the bond's regular ends: the bond the two ends predict (G = F) or its
/// rate (G = Fdot).
template <int Dim>
inline Vec<Dim> predicted_bond(const HourglassBond<Dim>& bond, const Mat<Dim>& G_i,
                               const Mat<Dim>& G_j) {
  Vec<Dim> predicted = Vec<Dim>::Zero();
  if (bond.regular_i) predicted.noalias() += G_i * bond.X_ij;
  if (bond.regular_j) predicted.noalias() += G_j * bond.X_ij;
  return predicted;
}

/// The hourglass error of the bond, summed over its regular ends and projected on e_ij: with the
/// elastic spring, (F_i + F_j) X_ij . e_ij - ends r_ij; in plastic flow, its rate (Fdot_i +
/// Fdot_j) X_ij . e_ij - ends v_ij . e_ij. `predicted`: predicted_bond; `actual`: r_ij or
/// v_ij . e_ij.
template <int Dim>
inline double hourglass_error(const Vec<Dim>& predicted, const Vec<Dim>& e_ij, double ends,
                              double actual) {
  return predicted.dot(e_ij) - ends * actual;
}

/// f_ij = coefficient delta_sum / 2 e_ij, coefficient = w alpha M_ij omega_ij (the bond's
/// hourglass weight).
template <int Dim>
inline Vec<Dim> hourglass_force(double coefficient, double delta_sum, const Vec<Dim>& e_ij) {
  return (coefficient * 0.5 * delta_sum) * e_ij;
}

/// The control's pair force from the ends' predictors G (F or Fdot), the bond's measured `actual`
/// (r_ij or v_ij . e_ij) and the modulus (M_ij or Z_ij).
template <int Dim>
inline HourglassTerm<Dim> hourglass_term(const HourglassBond<Dim>& bond, const Mat<Dim>& G_i,
                                         const Mat<Dim>& G_j, double actual, double modulus) {
  const double ends = (bond.regular_i ? 1.0 : 0.0) + (bond.regular_j ? 1.0 : 0.0);
  const double delta_sum = hourglass_error(predicted_bond(bond, G_i, G_j), bond.e_ij, ends, actual);
  const double coefficient = bond.w_alpha * modulus * bond.omega_ij;
  return {hourglass_force(coefficient, delta_sum, bond.e_ij), coefficient};
}

/// Ganzenmueller's hourglass spring (2015, section 3): the bond's error against F_i X_ij and
/// F_j X_ij, delta_ij^i + delta_ij^j = (F_i + F_j) X_ij . e_ij - 2 r_ij (hourglass_error: over
/// the regular ends), is restored by
///   f_ij = w alpha M_ij omega_ij (delta_ij^i + delta_ij^j) / 2 e_ij,  M_ij = (M_i + M_j) / 2,
/// M = longitudinal_modulus. It vanishes for every affine motion, is central and antisymmetric.
template <int Dim>
inline HourglassTerm<Dim> hourglass_spring_term(const HourglassBond<Dim>& bond, const Mat<Dim>& F_i,
                                                const Mat<Dim>& F_j, double M_i, double M_j) {
  return hourglass_term(bond, F_i, F_j, bond.r, hourglass_spring_modulus(M_i, M_j));
}

/// The hourglass damper in plastic flow, as Ganzenmueller's Smooth Mach Dynamics switches to a
/// viscous hourglass force for plastically deforming particles (LAMMPS MACHDYN, pair smd/tlsph):
/// the spring's force with M_ij delta replaced by Z_ij ddelta, the error's rate ddelta_ij^i +
/// ddelta_ij^j = (Fdot_i + Fdot_j) X_ij . e_ij - 2 v_ij . e_ij, Z_ij = (Z_i + Z_j) / 2 (h_i +
/// h_j) / 2, Z = impedance. It vanishes for every affine velocity field, is central and
/// antisymmetric.
template <int Dim>
inline HourglassTerm<Dim> hourglass_damper_term(const HourglassBond<Dim>& bond,
                                                const Mat<Dim>& Fdot_i, const Mat<Dim>& Fdot_j,
                                                double Z_i, double Z_j, double h_i, double h_j) {
  return hourglass_term(bond, Fdot_i, Fdot_j, bond.v_ij.dot(bond.e_ij),
                        hourglass_damper_modulus(Z_i, Z_j, h_i, h_j));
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

/// Particle i's sums over its bonds, and the rates they make. The stress sum is split as
/// sum_j w V0_j (P_i B_i + P_j B_j) grad0 W_ij = P_i B_i stress_own + stress_neighbours, so that
/// P_i B_i multiplies once per particle.
template <int Dim>
struct BondSums {
  Vec<Dim> stress_own = Vec<Dim>::Zero();         ///< sum_j w V0_j grad0 W_ij
  Vec<Dim> stress_neighbours = Vec<Dim>::Zero();  ///< sum_j w V0_j P_j B_j grad0 W_ij
  Vec<Dim> viscous = Vec<Dim>::Zero();            ///< -sum_j m_j Pi_ij grad W_ij
  Vec<Dim> hourglass = Vec<Dim>::Zero();          ///< sum_j f_ij
  double viscous_heating = 0.0;                   ///< 1/2 sum_j m_j Pi_ij v_ij . grad W_ij
  double hourglass_work = 0.0;                    ///< -1/2 sum_j f_ij . v_ij
  double spring_stiffness = 0.0;                  ///< sum_j |df_ij / d delta|, elastic bonds [N/m]
  double damping = 0.0;  ///< sum_j |df_ij / d ddelta|, flowing bonds [N s/m]

  /// A stress_term and the neighbour's P_j B_j.
  void add_stress(const Vec<Dim>& wV0_dW, const Mat<Dim>& PB_j) {
    stress_own += wV0_dW;
    stress_neighbours.noalias() += PB_j * wV0_dW;
  }
  /// A monaghan_viscous_term.
  void add_viscous(const ViscousTerm<Dim>& term) {
    viscous -= term.force;
    viscous_heating += term.heating;
  }
  /// An hourglass term of the spring (flowing = false) or of the damper, whose work
  /// -1/2 f_ij . v_ij goes into the internal energy.
  void add_hourglass(const HourglassTerm<Dim>& term, const Vec<Dim>& v_ij, bool flowing) {
    (flowing ? damping : spring_stiffness) += term.coefficient;
    hourglass += term.force;
    hourglass_work -= 0.5 * term.force.dot(v_ij);
  }

  /// a_i from m_i a_i = V0_i (P_i B_i stress_own + stress_neighbours) + sum_j f_ij
  /// - m_i sum_j m_j Pi_ij grad W_ij.
  Vec<Dim> acceleration(const Mat<Dim>& PB_i, double V0_i, double m_i) const {
    const Vec<Dim> stress = PB_i * stress_own + stress_neighbours;
    return (V0_i * stress + hourglass) / m_i + viscous;
  }
  /// The viscous heating and the hourglass work per unit mass, added to the stress power.
  double energy_rate(double m_i) const { return viscous_heating + hourglass_work / m_i; }
  /// hourglass_time_step of the bonds' springs and dampers.
  double time_step(double m_i) const { return hourglass_time_step(spring_stiffness, damping, m_i); }
};

}  // namespace shard::total_lagrangian
