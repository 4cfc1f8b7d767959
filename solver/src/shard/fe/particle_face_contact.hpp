#pragma once
// The contact between SPH particles and the surface of an FE part (docs/solver.md, "SPH-FE
// contact"): node-to-surface penalty contact with the particles as the slave nodes and the
// part's boundary faces as the master segments (after De Vuyst, Vignjevic & Campbell 2005, Int.
// J. Impact Eng. 31:1054, and the contact of Vignjevic, De Vuyst & Campbell 2006, CMES 13:35).
//
// Each boundary quadrilateral (fe/hex_surface.hpp) is split into four triangles about its node
// average c = (x_0 + x_1 + x_2 + x_3) / 4, so a warped face is followed exactly. A particle at y
// takes the triangle nearest to it (the lowest index on a tie) and its closest point q there
// (boundaries/closest_point.hpp); its signed distance is d = +|y - q| on the outer side of the
// triangle and -|y - q| behind it, its direction g = sign(d) (y - q) / |y - q| (the triangle's
// outward normal n when y is on it). The force on the particle is
//   F_i = f(d) g   (the potential of fe/particle_face_potential.hpp)
// and the face's nodes take -w_a F_i, w_a the weights of q in the face's nodes (q's barycentric
// coordinates in its triangle, the share of c split equally among the four nodes). The weights
// sum to one, so the momentum the particles gain the part loses, to round-off; F_i and the nodal
// forces are minus the gradients of E(d) for every position of q on the face (dd/dx_a = -w_a g),
// so the contact is conservative.
//
// Coulomb friction (contact/coulomb_friction.hpp) acts on the tangential part v_t of the
// relative velocity v_i - sum_a w_a v_a, with the reduced mass of m_i and sum_a w_a m_a, on both
// sides in the same way; its heat, -F_t . v_t, goes to the particle.
//
// The forces are evaluated where the particles' rates are, with the particles at their
// predicted state x_{n+1} and the nodes at x_{n+1} after their drift (fe/fe_parts.hpp), and both
// sides take them in the same two half kicks. The nearby faces come from a bucket grid
// (boundaries/facet_grid.hpp) built with the reach plus a skin of half the reach, and built again
// only when a node has moved more than the skin since: a step allocates nothing otherwise.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/boundaries/facet_grid.hpp"
#include "shard/contact/coulomb_friction.hpp"
#include "shard/core/state_archive.hpp"
#include "shard/core/time_step_vote.hpp"
#include "shard/fe/hex_mesh.hpp"
#include "shard/fe/hex_surface.hpp"
#include "shard/fe/particle_face_contact_definition.hpp"
#include "shard/fe/particle_face_potential.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

/// One SPH body's contact with the part, resolved from its definition.
struct ParticleFaceInteraction {
  int body = 0;  ///< index into Model::body_names
  ParticleFacePotential potential;
  double stiffness = 0.0;         ///< K, Pa
  double exponent = 4.0;          ///< n
  double spacing = 0.0;           ///< dp, m
  double smoothing_length = 0.0;  ///< h_c, m
  bool stiffness_from_rule = false;
  /// K n (n - 1) lambda, Pa: the modulus the contact acts with at d = dp / 2.
  double modulus = 0.0;
  CoulombFriction friction;
};

/// Resolves the definition of the contact between SPH body `definition.body` of `particles` (p,
/// c set by the EOS) and an FE part whose elements have the P-wave modulus rho c^2
/// `part_modulus` (their mean, Pa), by the rules of contact/contact_interaction.hpp with the SPH
/// body's mean spacing and smoothing length and M = min(M_SPH, M_FE). Throws
/// std::invalid_argument naming the bodies for a body without particles, an exponent <= 1, a
/// given stiffness or spacing that is not positive, negative friction coefficients, mu_s < mu_d,
/// or no modulus.
ParticleFaceInteraction resolve_particle_face_contact(
    const ParticleFaceContactDefinition& definition, const Particles<3>& particles,
    const std::vector<std::string>& body_names, const std::string& part_name, double part_modulus,
    const Kernel<3>& kernel);

class ParticleFaceContact {
 public:
  ParticleFaceContact() = default;
  /// The contact of the interactions' bodies with the surface of `mesh` (its boundary faces;
  /// none are found without interactions).
  ParticleFaceContact(const HexMesh& mesh, std::vector<ParticleFaceInteraction> interactions);

  /// Adds the contact and friction forces to the first `rated` particles' p.a and the friction
  /// heat to p.de, and the reactions to node_forces (N, one per node of `mesh`, added to); dt
  /// (s) is the step the friction's stick cap uses (0: none). Stress particles take no part.
  void add_forces(Particles<3>& p, std::size_t rated, const HexMesh& mesh, double dt,
                  std::vector<Vec<3>>& node_forces);

  /// Lowers vote.dt to the contact's limit over the particles in contact at the last add_forces:
  /// cfl h_c / sqrt(M / rho_i), and 4 cfl / omega_i with omega_i^2 = V_i^2 (-df/dd) / m_i the
  /// particle's frequency on the potential where it is (the first is the particle-particle
  /// contact's; the second holds a particle deep in the potential's stiff part).
  void limit_time_step(const Particles<3>& p, double cfl, TimeStepVote& vote) const;

  const std::vector<ParticleFaceInteraction>& interactions() const { return interactions_; }
  /// The potential energy stored in the contact (J), as of the last add_forces.
  double energy() const { return energy_; }
  /// Per interaction, the force (N) the part exerts on the SPH body, as of the last add_forces.
  std::span<const Vec<3>> interaction_forces() const { return interaction_forces_; }
  /// The number of particles behind a face (d < 0) at the last add_forces.
  long penetrating_particles() const { return penetrating_; }
  /// The boundary faces.
  const std::vector<HexFace>& faces() const { return faces_; }

  /// The per-particle state of the last add_forces (the next vote reads it) and the energy.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);

 private:
  /// Builds the grid of the triangles' boxes at the mesh's current positions.
  void build_grid(const HexMesh& mesh);
  bool grid_is_stale(const HexMesh& mesh) const;

  std::vector<ParticleFaceInteraction> interactions_;
  std::vector<int> interaction_of_body_;  ///< per body: index into interactions_, -1 for none
  std::vector<HexFace> faces_;
  double reach_ = 0.0;                  ///< the largest potential reach, m
  double skin_ = 0.0;                   ///< m
  FacetGrid<3> grid_;                   ///< over the triangles 4 f + e (face f, edge e)
  std::vector<Vec<3>> grid_positions_;  ///< the nodes' positions when the grid was built
  std::vector<FacetGrid<3>::Box> boxes_;
  // Per particle, as of the last add_forces.
  std::vector<std::int32_t> triangle_;         ///< the triangle in contact, -1 for none
  std::vector<double> gap_;                    ///< d, m
  std::vector<Vec<3>> force_;                  ///< on the particle (normal and friction), N
  std::vector<std::array<double, 4>> weight_;  ///< w_a of the face's nodes
  std::vector<Vec<3>> interaction_forces_;
  double energy_ = 0.0;
  long penetrating_ = 0;
};

}  // namespace shard
