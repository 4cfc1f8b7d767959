#pragma once
// An explicit FE part of 8-node hexahedra on its own (docs/solver.md, "Explicit finite
// elements"): its mesh, its elements' one-point integration points with their material state, the
// hourglass control, lumped masses, the element time step and a kick-drift-kick step.
//
// The integration points are a Particles<3>, one per element, so that a material is written once:
// the same update_thermodynamic_state (EOS, p and the longitudinal c), set_deviatoric_stress_rate
// (Jaumann rate from L) and return_to_yield_surface (radial return, plastic strain, heating,
// Johnson-Cook failure) that update SPH particles update the elements. Of the particle fields an
// element point uses: x (centroid), v (mean velocity), m (element mass), rho (= m / V, exact mass
// conservation), e, de, p, c, q (bulk viscosity), S, dS, L, the material fields (eps_p,
// eps_p_rate, T, sigma_eq, D_f, D_t), h (the characteristic length of the time step,
// hexahedron.hpp), material and id (the element index).
//
// The step is the central-difference method of explicit FE codes (Belytschko, Liu & Moran 2000,
// Nonlinear Finite Elements for Continua and Structures, box 6.1) in kick-drift-kick form:
//   v_{n+1/2} = v_n + dt/2 a_n;  x_{n+1} = x_n + dt v_{n+1/2};
//   L_{n+1/2} from v_{n+1/2} on the midpoint configuration x_n + dt/2 v_{n+1/2};
//   S_{n+1} = return(S_n + dt dS/dt(S_n, L_{n+1/2}));  Q_{n+1} = Q_n + dt c_s g_{n+1/2};
//   e_{n+1} = e_n + dt/rho_{n+1/2} ((S_n + S_{n+1})/2 : D - ((p_n + p_{n+1})/2 + q) tr D), with
//   p_{n+1} from one predictor pass (exact for an EOS that does not depend on e);
//   a_{n+1} = f(sigma_{n+1}, x_{n+1}) / m;  v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}.
// The stress is a function of the half-step velocities, as in every explicit FE code, not of a
// predicted state: integration/leapfrog.hpp's predictor, on a hypoelastic stress, is Heun's
// method, whose amplification factor sqrt(1 + (omega dt)^4 / 4) exceeds one for every
// oscillation. Measured on the bar of tests/solver/fe/test_hex_solid.cpp (cubes of side a): with
// it the energy grew by 9e-4 in 550 steps at dt = 0.17 a / c and without bound at 0.52 a / c;
// with the central difference it is conserved to the figures of docs/solver.md.

#include <cstdint>
#include <string>
#include <vector>

#include "shard/core/state_archive.hpp"
#include "shard/fe/fe_wall.hpp"
#include "shard/fe/hex_hourglass.hpp"
#include "shard/fe/hex_mesh.hpp"
#include "shard/materials/material.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

struct HexSolidParameters {
  HexHourglassParameters hourglass{};
  /// The bulk viscosity (Wilkins 1980, J. Comput. Phys. 36:281; the form of Hallquist's LS-DYNA
  /// Theory Manual 2006) in compression, tr D < 0:
  ///   q = rho l (C_q l (tr D)^2 - C_l c tr D),  l = V^(1/3),
  /// added to the pressure of the element's stress; zero in expansion.
  double quadratic_viscosity = 1.5;  ///< C_q, 1
  double linear_viscosity = 0.06;    ///< C_l, 1
  /// The fraction of the element time step that stable_time_step() returns, 1.
  double time_step_fraction = 0.9;
};

/// The energies of the part, J.
struct HexSolidEnergies {
  double kinetic = 0.0;    ///< sum_nodes m |v|^2 / 2
  double internal = 0.0;   ///< sum_elements m e
  double hourglass = 0.0;  ///< the work of the hourglass forces (stored or dissipated)
  /// The work the prescribed components and the rigid walls did on the nodes since the start
  /// (boundaries/constraint_work.hpp): total() - constraint_work is what a part conserves.
  double constraint_work = 0.0;
  double total() const { return kinetic + internal + hourglass; }
};

class HexSolid {
 public:
  /// Takes the mesh (its current positions x are the initial configuration; v its initial
  /// velocities) and each element's material index. Each element starts at its material's
  /// reference_density with e = 0, S = 0 and T = 298 K (points() may be changed before start());
  /// its mass rho V is shared equally by its eight nodes (the lumped mass). Throws
  /// std::invalid_argument for a mesh with an element of non-positive Jacobian
  /// (check_element_orientation), a material index out of range or a material without a
  /// reference density.
  HexSolid(HexMesh mesh, std::vector<Material> materials,
           std::vector<std::int32_t> element_material, HexSolidParameters parameters = {});

  /// Prescribes component i (0, 1, 2) of node n's velocity at `value` (m/s, constant in time, as
  /// the SPH particles' prescribed-velocity sets, boundaries/prescribed_velocity.hpp): a clamp
  /// (0), a roller or a symmetry plane (the normal component 0), a driven face. The component is
  /// set in v now and after each half kick, and its acceleration is zero after each force
  /// evaluation; the force the material exerts on it is the constraint's reaction
  /// (constraint_force). Throws std::invalid_argument for a node or component out of range, or a
  /// component prescribed already at another value.
  void prescribe_velocity(std::size_t node, int component, double value);
  /// The force the prescribed components exert on node n at the last force evaluation, N: in each
  /// prescribed component, minus the sum of the stress, hourglass and external forces (which the
  /// constraint cancels, the prescribed velocity being constant); zero in the others.
  Vec<3> constraint_force(std::size_t node) const;
  /// Adds a rigid plane the nodes may not cross (fe/fe_wall.hpp). Throws std::invalid_argument
  /// for a normal that is not a unit vector or a negative friction coefficient.
  void add_wall(const FeWall& wall);
  const std::vector<FeWall>& walls() const { return walls_; }
  /// Each wall's force on the nodes over the last step (its impulses at the drift and at the last
  /// half kick, divided by dt), N.
  const std::vector<Vec<3>>& wall_forces() const { return wall_forces_; }

  /// Evaluates the state and the rates at the current configuration: call once before the first
  /// step (and after changing points() or the mesh's velocities).
  void start();
  /// The stable step: time_step_fraction times the smallest element step
  ///   dt_k = l_k / (Q_k + sqrt(Q_k^2 + c_k^2)),  l_k = 2 c_k / omega_k (hexahedron.hpp),
  ///   Q_k = C_l c_k + C_q l_k |tr D_k| in compression (0 otherwise),
  /// with c_k the longitudinal wave speed (the bulk viscosity's share as in Hallquist 2006).
  double stable_time_step() const;
  /// The element that sets stable_time_step().
  std::size_t time_step_element() const;
  /// One kick-drift-kick step of length dt from time t (s; it places moving walls): advance(dt,
  /// t), then finish_step(dt), with the external forces of the last set_external_forces held over
  /// the step.
  void step(double dt, double t = 0.0);
  /// The step from time t (s) up to its last half kick: the half kick with a_n, the prescribed
  /// components and the walls' drift constraint on v_{n+1/2}, the drift, the elements' stress,
  /// energy and internal forces at x_{n+1}, and a_{n+1} from them and the external forces held.
  /// Between advance and finish_step a coupling sets the external forces of x_{n+1}
  /// (fe/fe_parts.hpp: the SPH-FE contact, evaluated with the particles at the same time).
  void advance(double dt, double t = 0.0);
  /// The last half kick v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}, then the walls' contact constraint
  /// and the prescribed components on v_{n+1}.
  void finish_step(double dt);
  /// Sets the external nodal forces (N, one per node, held until the next call; zero at the start)
  /// and the accelerations a = (f_stress + f_hourglass + f_external) / m from them. Throws
  /// std::invalid_argument for another count.
  void set_external_forces(const std::vector<Vec<3>>& forces);
  /// The external nodal forces held, N.
  const std::vector<Vec<3>>& external_forces() const { return f_external_; }

  HexSolidEnergies energies() const;
  /// The impulse (N s) the prescribed components and the rigid walls gave the nodes since the
  /// start, counted as constraint_work is: the momentum change the part owes to them.
  const Vec<3>& constraint_impulse() const { return constraint_impulse_; }

  /// Puts the state that decides the later steps under `prefix` in `archive` (for a checkpoint):
  /// the nodes' x, v and a, the external forces, the walls' forces (with walls), every field of the
  /// integration points, the stiffness-form hourglass forces, the hourglass velocities and energies
  /// and tr D of the last step.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  /// Takes back what save_state put, into a part made from the same mesh and materials (after
  /// start()); the geometry and the nodal forces are evaluated again from it, to the same bits.
  /// Throws StateArchiveError when the archive lacks an entry or holds another count.
  void restore_state(const StateArchive& archive, const std::string& prefix);

  const HexMesh& mesh() const { return mesh_; }
  HexMesh& mesh() { return mesh_; }
  /// The elements' integration points, one per element, in element order.
  const Particles<3>& points() const { return points_; }
  Particles<3>& points() { return points_; }
  const std::vector<Material>& materials() const { return materials_; }
  /// The stiffness-form hourglass forces Q_ialpha of element k, N.
  const HexHourglassForces& hourglass_forces(std::size_t k) const { return Q_[k]; }
  /// The hourglass part of the nodal forces at the last rate evaluation, N.
  const std::vector<Vec<3>>& hourglass_nodal_forces() const { return f_hourglass_; }
  /// The one-point (stress) part of the nodal forces at the last rate evaluation, N.
  const std::vector<Vec<3>>& stress_nodal_forces() const { return f_stress_; }
  const HexSolidParameters& parameters() const { return parameters_; }

 private:
  /// The nodal forces and accelerations from the elements' stress at the current positions
  /// (geometry_ set), with the hourglass forces Q of the stiffness form or those of the viscous
  /// form from the hourglass velocities g_, and the external forces held.
  void compute_forces();
  /// The prescribed components: the values in the velocities, zero in the accelerations.
  void constrain_velocities(std::vector<Vec<3>>& v) const;
  /// sum over the nodes of constraint_force(n) . v_n (W): the prescribed components' power.
  double prescribed_power() const;
  /// sum over the nodes of constraint_force(n) (N): the prescribed components' reaction.
  Vec<3> prescribed_reaction() const;
  /// Adds the constraints' work and impulse of a half kick of `half` (s) to constraint_work_ and
  /// constraint_impulse_: the velocity jump from v_before_constraints_ and the reaction's half
  /// kick.
  void add_constraint_effect(double half);
  void constrain_accelerations(std::vector<Vec<3>>& a) const;
  /// Applies the walls' rule (boundaries/kinematic_constraint.hpp) at time t to mesh_.v, adding
  /// each wall's impulse to wall_impulses_.
  template <class Rule>
  void constrain_walls(double t, const Rule& rule);
  /// h of every element from its geometry, rho, c and G (hexahedron.hpp).
  void set_characteristic_lengths();
  /// Element k's stable step, before time_step_fraction, s.
  double element_time_step(std::size_t k) const;

  HexMesh mesh_;
  std::vector<Material> materials_;
  HexSolidParameters parameters_;
  Particles<3> points_;
  std::vector<std::uint8_t> prescribed_;     ///< per node: bit i prescribes velocity component i
  std::vector<Vec<3>> prescribed_velocity_;  ///< per node: the prescribed values, m/s
  bool any_prescribed_ = false;              ///< whether a node has a prescribed component
  std::vector<FeWall> walls_;
  std::vector<Vec<3>> wall_impulses_, wall_forces_;  ///< per wall, N s and N
  double constraint_work_ = 0.0;                     ///< J, HexSolidEnergies::constraint_work
  Vec<3> constraint_impulse_ = Vec<3>::Zero();       ///< N s, constraint_impulse()
  std::vector<Vec<3>> v_before_constraints_;         ///< the nodes' velocities, m/s
  double step_end_time_ = 0.0;                       ///< t + dt of the step under way, s
  double touching_length_ = 0.0;  ///< the smallest element edge at the start, m (wall tolerance)
  // Node -> (element, local node) incidence, CSR, for the parallel gather of nodal forces.
  std::vector<std::size_t> incidence_offsets_;
  std::vector<std::int32_t> incidence_;  ///< 8 k + I
  // Per element.
  std::vector<HexGeometry> geometry_;  ///< at the current positions
  std::vector<Eigen::Matrix<double, 3, 8>> element_forces_, element_hourglass_forces_;
  std::vector<HexHourglassForces> Q_;  ///< stiffness form: the accumulated forces
  std::vector<HexHourglassForces> g_;  ///< hourglass velocities of the last step
  std::vector<double> hourglass_energy_;
  std::vector<double> trace_D_;        ///< tr D of the last step, 1/s
  std::vector<double> e_old_, p_old_;  ///< e_n and p_n during a step
  std::vector<double> rho_middle_;     ///< rho at the midpoint configuration during a step
  std::vector<Mat<3>> S_old_;          ///< S_n during a step
  // Per node.
  std::vector<Vec<3>> f_stress_, f_hourglass_, f_external_;
};

}  // namespace shard
