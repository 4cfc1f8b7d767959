#pragma once
// One body pair's contact as the time loop uses it: the potential (contact_potential.hpp) with
// its fixed smoothing length, and the friction, resolved from a ContactDefinition and the bodies'
// initial state.
//
// Defaults, each from a rule (the stiffness rule is this project's, see below):
// - dp = (dp_a + dp_b) / 2, dp_b the mean over body b of (m_i / rho_i)^(1/Dim) at t = 0 (the
//   presentation's average particle spacing);
// - h_c = (h_a + h_b) / 2, the bodies' mean initial smoothing lengths; the contact reaches
//   kappa h_c;
// - K: the pair's contact pressure p_c(r) changes, for a relative change of the pair distance at
//   r = dp, as the softer body's pressure changes with its volumetric strain in uniaxial
//   compression: -dp_c / d(ln r) = M, M = min(M_a, M_b), M_b = mean rho_i c_i^2 over body b at
//   t = 0 (c the longitudinal wave speed of a solid, the P-wave modulus). With p_c = K n (W /
//   W(dp))^(n-1) this gives
//     K = M / (n (n - 1) lambda),   lambda = -W'(dp) dp / W(dp).
//   So a pair across the interface is about as stiff as a pair inside the softer body. (SPHinXsys
//   takes rho0 c0^2 for its contact stiffness and LAMMPS' smd/hertz half of Young's modulus: the
//   same order.) For the cubic spline at h = 1.3 dp and n = 4, K = M / 19.86, and the contact
//   pressure of two facing lattice layers one spacing apart is 0.86 K.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/contact/contact_definition.hpp"
#include "shard/contact/contact_potential.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

struct ContactInteraction {
  int body_a = 0;
  int body_b = 0;
  ContactPotential potential;
  double spacing = 0.0;           ///< dp, m
  double smoothing_length = 0.0;  ///< h_c, m
  bool stiffness_from_rule = false;
  /// K n (n - 1) lambda, Pa: the modulus the contact acts with at r = dp (the rule's M when K is
  /// the rule's; larger for a stiffer K given in the case). Sets the contact's Courant limit.
  double modulus = 0.0;
  CoulombFriction friction;
};

/// Means over a group of particles (a body, or a material) at t = 0: spacing (m/rho)^(1/Dim), h
/// and rho c^2, and the particle count; the defaults above come from them. Stress particles
/// (formulations/stress_point.hpp) take no part in contact and are left out: the velocity
/// particles, on the lattice's nodes, are the surface that meets the other body.
struct ParticleGroupMeans {
  double spacing = 0.0;
  double smoothing_length = 0.0;
  double modulus = 0.0;
  std::size_t count = 0;
};

/// The means of each group k < group_count, group[i] naming particle i's. Throws
/// std::invalid_argument for a group index out of range.
template <int Dim>
std::vector<ParticleGroupMeans> particle_group_means(const Particles<Dim>& particles,
                                                     std::span<const std::int32_t> group,
                                                     std::size_t group_count);

/// K = M / (n (n - 1) lambda) of the stiffness rule above.
template <int Dim>
double contact_stiffness_rule(double modulus, double exponent, double spacing,
                              double smoothing_length, const Kernel<Dim>& kernel);

/// Resolves each definition against the bodies' initial particles (p, c set by the EOS). Throws
/// std::invalid_argument naming the bodies when a body has no particles, two bodies are the same
/// or share a continuum (they already interact through SPH sums), an exponent is <= 1, a given
/// stiffness or spacing is not positive, friction coefficients are negative or mu_s < mu_d, or the
/// rule finds no modulus (a body with rho c^2 = 0: give the stiffness).
template <int Dim>
std::vector<ContactInteraction> resolve_contacts(const std::vector<ContactDefinition>& definitions,
                                                 const Particles<Dim>& particles,
                                                 const std::vector<std::string>& body_names,
                                                 const Kernel<Dim>& kernel);

}  // namespace shard
