#pragma once
// `stress-point`: non-collocational SPH (Vignjevic, Campbell & Libersky 2000, CMAME 184:67, "A
// treatment of zero-energy modes in the smoothed particle hydrodynamics method"; the reference
// presentation, "Non-Collocational SPH"). Two particle sets per body: velocity particles (mass,
// position, velocity; Particles::stress_point = 0) and stress particles (density, stress, energy,
// material state; stress_point = 1) on staggered lattices. The velocity gradient is evaluated at
// the stress particles from the velocity particles' velocities, and the momentum at the velocity
// particles from the stress particles' stress, so a velocity field that alternates from one
// velocity particle to the next strains the stress particles between them: the zero-energy mode of
// collocated SPH is resisted.
//
// At stress particle s, over its velocity neighbours I (x_Is = x_I - x_s, V_I = m_I / rho_I, the
// velocity particles' constant volumes, W_sI = W(x_s - x_I, h_sI)):
//   psi_sI = V_I W_sI (c_0 + c . x_Is), with (c_0, c) such that sum_I psi_sI = 1 and
//            sum_I psi_sI x_Is = 0    (first-order reproducing kernel: linear interpolation)
//   G_sI   = A_s^-T grad_s W_sI,  A_s = sum_I V_I x_Is (x) grad_s W_sI   (corrected gradient)
//   B_sI   = V_I G_sI - psi_sI sum_J V_J G_sJ
// so that sum_I B_sI = 0 and sum_I x_I (x) B_sI = I exactly. Then
//   velocity gradient  L_s = sum_I v_I (x) B_sI            (exact for a linear velocity field)
//   continuity         drho_s/dt = -rho_s tr L_s
//   energy             de_s/dt = sigma_s : L_s / rho_s
//   momentum           m_I dv_I/dt = -sum_s V_s sigma_s B_sI
//   stress particles   dx_s/dt = v_s = sum_I psi_sI v_I  (they move with the interpolated velocity)
// with sigma_s = S_s - (p_s + q_s) I and V_s = m_s / rho_s. The momentum is the exact adjoint of
// the velocity gradient, as in finite elements: the forces sum to zero (sum_I B_sI = 0: linear
// momentum to round-off) and their power is minus the stress power, sum_I v_I . F_I =
// -sum_s V_s sigma_s : L_s (energy conserved to round-off in the semi-discrete equations).
// Artificial viscosity is the von Neumann-Richtmyer bulk viscosity q_s at the stress particles from
// tr L_s (Monaghan's pair viscosity has no pairs of like particles here and is refused).
// Zero-energy-mode viscosity (viscous hourglass control, as Flanagan & Belytschko 1981, IJNME
// 17:679, damp the velocities orthogonal to the linear fields of an element). In 2D and 3D the
// stress particles resist the checkerboard of the velocity particles only weakly (an oscillation
// of period about 30 dx / c_L: the kernel averages it over the support), and nothing damps it:
// its strain is mostly deviatoric, which the bulk viscosity does not see. So at each stress
// particle the velocities of its stencil are fitted by the weighted least-squares linear field
// (weights w_I = V_I W_sI, the moments M of the reproducing kernel; v ~ a + G x_Is), and their
// misfit dv_I = v_I - a - G x_Is is damped:
//   F_I += -alpha (m_s c_s / h_s) (w_I / sum_J w_J) dv_I,
//   de_s/dt += alpha (c_s / h_s) sum_I (w_I / sum_J w_J) abs(dv_I)^2 >= 0.
// The misfit of a least-squares fit is orthogonal to the fitted fields in its weights (sum_I w_I
// dv_I = 0, sum_I w_I dv_I (x) x_Is = 0): the forces sum to zero and have no moment (linear and
// angular momentum), a linear field (rigid motion, uniform strain rate) feels nothing, and the
// kinetic energy they take, -sum_I F_I . v_I = -sum_I F_I . dv_I, is exactly the heat given to the
// stress particle (energy; at a held velocity particle the support takes the force). A smooth
// field of wavenumber k has a misfit of order (k h)^2 v, so a wave loses a fraction of order
// alpha (k h)^3 of its amplitude per period (third order; measured below), while the checkerboard
// is damped at the rate of order alpha c / h. alpha = FormulationSettings::
// stress_point_hourglass_viscosity (case file: [stress_point] hourglass_viscosity), default 0.1;
// measured (tests/verification/test_stress_point_bar.cpp, test_stress_point_waves.cpp): the 2D
// checkerboard's energy falls below 1 % of the collocated mode's, a plane shear wave at 20 cells
// per wavelength loses 0.16 % of its amplitude over two periods, and frequencies are unchanged.
// A stress particle whose moments are singular (Shepard's weights above) is not damped.
// Velocity particles carry no stress: their rho, e and S stay as set, their L is zero.
// The time step: omega_I^2 = (1/m_I) sum_s V_s rho_s c_s^2 abs(B_sI) sum_J abs(B_sJ) bounds
// (Gershgorin) the frequencies of the rows of the stiffness K_IJ = sum_s V_s rho_s c_s^2 B_sI .
// B_sJ; each stress particle's signal-speed factor h_s omega_s / (2 c_s), omega_s the largest
// omega_I of its stencil, makes the Courant step cfl h_s / (c_s factor) = 2 cfl / omega_s, inside
// the explicit scheme's stability limit dt < 2 / omega for cfl < 1.
// Essential boundary conditions act on the velocity particles directly (prescribed velocities,
// boundaries/prescribed_velocity.hpp), as on the nodes of a finite element mesh.
// The stress particles' mass m_s = rho_s V_s gives their volume; the diagnostics count the mass,
// momentum and kinetic energy of the velocity particles and the internal energy of all.

#include <vector>

#include "shard/formulations/formulation.hpp"
#include "shard/formulations/velocity_followers.hpp"

namespace shard {

template <int Dim>
class StressPointSph final : public Formulation<Dim>, public VelocityFollowers<Dim> {
 public:
  /// Throws std::invalid_argument for Monaghan viscosity (see above) and a negative
  /// zero-energy-mode viscosity.
  explicit StressPointSph(const FormulationSettings& settings);
  std::string_view name() const override { return "stress-point"; }
  bool integrates_density() const override { return true; }
  void compute_rates(Particles<Dim>& particles, const PairList& pairs) override;
  std::span<const double> signal_speed_factors() const override { return factors_; }
  /// The second set's stencils and forces of the last rates (follow_velocities of the next step
  /// reads them before its rates) and the signal-speed factors (the next vote reads them).
  void save_state(StateArchive& archive) const override;
  void restore_state(const StateArchive& archive) override;
  /// a_s = sum_I psi_sI a_I again, from the velocity particles' final accelerations: the contact
  /// forces act on the velocity particles after compute_rates, and a stress particle that missed
  /// them would run on through the surface its velocity particles were stopped at.
  void complete_rates(Particles<Dim>& particles) override;
  /// v_s = sum_I psi_sI v_I from the constrained velocities of the velocity particles: a wall
  /// stops a node by its velocity, not by a force, and a stress particle that integrated the
  /// node's acceleration instead would run on into the wall (measured: the lowest stress particles
  /// of a bar pressed on a wall reached it, 0.21 dx below their cell's Gauss point, in 3 us).
  void follow_velocities(std::span<Vec<Dim>> v) const override;

 private:
  using Moment = Eigen::Matrix<double, Dim + 1, Dim + 1>;
  using Row = Eigen::Matrix<double, Dim + 1, 1>;
  using Fit = Eigen::Matrix<double, Dim + 1, Dim>;
  /// The moments of a stress particle's stencil.
  struct StencilMoments {
    Moment M;          ///< sum_I V_I W_sI p_I p_I^T, p_I = (1, x_Is / h_s): reproducing kernel
    Mat<Dim> A;        ///< sum_I V_I x_Is grad W^T: gradient correction
    Fit moments_of_v;  ///< sum_I V_I W_sI p_I v_I^T (zero-energy-mode viscosity)
  };
  /// L_s and the zero-energy-mode viscosity's heating of a stress particle.
  struct StencilRates {
    Mat<Dim> L;
    double heating;  ///< J/(kg s)
  };

  /// The entries (velocity particle, psi, B) of every stress particle, and L_s and its rates.
  void stress_particle_rates(Particles<Dim>& p, const PairList& pairs);
  /// offsets_ from the velocity particles among each stress particle's neighbours, and the
  /// entries' arrays sized to them.
  void size_stencils(const Particles<Dim>& p, const PairList& pairs);
  /// The entries of stress particle k (velocity particle, V_I W_sI, V_I grad W_sI) and the
  /// moments of its stencil.
  StencilMoments gather_stencil(const Particles<Dim>& p, const PairList& pairs, std::size_t k);
  /// psi_sI and B_sI of stress particle k's entries from the moments (the viscosity's forces
  /// first), and L_s from them.
  StencilRates complete_stencil(const Particles<Dim>& p, std::size_t k,
                                const StencilMoments& moments);
  /// drho, q, sigma_s and de of stress particle k from its L and the viscosity's heating.
  void set_stress_particle_rates(Particles<Dim>& p, std::size_t k, const StencilRates& rates);
  /// The force on each velocity particle of stress particle k's stencil and k's share of its
  /// stiffness.
  void stencil_forces(const Particles<Dim>& p, std::size_t k);
  /// m_I dv_I/dt = -sum_s V_s sigma_s B_sI, then the stress particles' interpolated v and a.
  void velocity_particle_rates(Particles<Dim>& p);
  /// a_s = sum_I psi_sI a_I over the free velocity particles of each stress particle's stencil.
  void interpolate_stress_particle_accelerations(Particles<Dim>& p) const;

  Kernel<Dim> kernel_;
  ArtificialViscosity viscosity_;
  double hourglass_viscosity_ = 0.0;  ///< alpha of the zero-energy-mode viscosity
  // Per stress particle s (in particle order), its entries [offsets_[s], offsets_[s + 1]).
  std::vector<std::size_t> stress_particles_;  ///< particle indices of the stress particles
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> entry_particle_;  ///< I
  std::vector<double> entry_psi_;            ///< psi_sI
  std::vector<Vec<Dim>> entry_B_;            ///< B_sI
  std::vector<Vec<Dim>> entry_force_;        ///< -V_s sigma_s B_sI + the viscosity's, on I
  std::vector<double> entry_stiffness_;      ///< s's share of I's Gershgorin row sum of K
  std::vector<Mat<Dim>> sigma_;              ///< sigma_s, per stress particle
  std::vector<Vec<Dim>> force_;              ///< per particle, scratch
  std::vector<double> stiffness_;            ///< per particle: Gershgorin row sum of K, scratch
  std::vector<double> factors_;              ///< per particle: signal-speed factor (>= 1)
};

extern template class StressPointSph<1>;
extern template class StressPointSph<2>;
extern template class StressPointSph<3>;

}  // namespace shard
