#pragma once
// The contact package: the penalty-potential contact (contact_potential.hpp) and Coulomb friction
// (coulomb_friction.hpp) between particles of bodies in contact, over the contact pairs the
// neighbour search lists beside the SPH pairs. It adds its forces to the accelerations after the
// formulation's rates, its friction heat to the energy rates, and keeps what it did for output:
// the contact force, pressure and energy of every particle, the total force between each body
// pair and the potential energy stored in the contacts.
//
// Self-contact of a body whose bonds are broken goes through the same pair force once fracture
// lists such pairs (docs/architecture.md, "Fracture and fragments").

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "shard/contact/contact_interaction.hpp"
#include "shard/core/time_step_vote.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/particles/field_info.hpp"
#include "shard/particles/particles.hpp"
#include "shard/physics/physics_package.hpp"

namespace shard {

/// The fields the contact package writes, per particle.
namespace fields {
inline constexpr FieldInfo contact_force{"contact_force", "f_c", "N",
                                         "force of the contacts on the particle (normal and "
                                         "friction; N/m in 2D, N/m^2 in 1D)",
                                         FieldRank::vector};
inline constexpr FieldInfo contact_pressure{
    "contact_pressure", "p_c", "Pa",
    "normal contact force over the particle's face area (m/rho)^((Dim-1)/Dim)", FieldRank::scalar};
inline constexpr FieldInfo contact_energy{"contact_energy", "E_c", "J",
                                          "half the potential energy of the particle's contact "
                                          "pairs (J/m in 2D, J/m^2 in 1D)",
                                          FieldRank::scalar};
}  // namespace fields

template <int Dim>
class BodyContact final : public PhysicsPackage<Dim> {
 public:
  BodyContact() = default;
  /// body_names: indexed by Particles::body (the interactions' body_a, body_b), for the names of
  /// the interface forces.
  BodyContact(std::vector<ContactInteraction> interactions, std::vector<std::string> body_names,
              KernelType kernel);

  bool empty() const { return interactions_.empty(); }
  const std::vector<ContactInteraction>& interactions() const { return interactions_; }
  /// For NeighbourSearch::set_contact_reach: kappa h_c for the body pairs in contact, 0 elsewhere.
  std::vector<double> reach_table() const;
  /// Lists the contact pairs of the body pairs in contact (reach_table()).
  void configure(NeighbourSearch<Dim>& search) const override;
  /// The largest kappa h_c, m (0 without interactions).
  double reach() const override;

  /// Adds the contact and friction forces of the pairs to p.a and the friction heat to p.de;
  /// dt (s) is the step the friction's stick cap uses (0: no cap). Sets the outputs below.
  /// Only the first `rated` particles are rated (all by default): with symmetry planes or
  /// periodic boundaries the image particles after them are partners only, and the energy, the
  /// interaction forces and the per-particle outputs are then the modelled part's (each pair
  /// with an image partner counts its share, as in the whole problem).
  void add_rates(Particles<Dim>& p, const PairList& contact_pairs, double dt,
                 std::size_t rated = static_cast<std::size_t>(-1));
  /// The same over the inputs' contact pairs, step and rated particles.
  void add_rates(Particles<Dim>& p, const RateInputs& inputs) override {
    add_rates(p, inputs.contact_pairs, inputs.dt, inputs.rated);
  }

  /// The contact's Courant limit: over the particles that carried a contact force at the last
  /// add_rates, dt_i = cfl h_c / sqrt(M_c / rho_i), M_c the interaction's modulus (the stiffness
  /// K n (n - 1) lambda at r = dp). Lowers vote.dt to it where smaller, naming the particle and
  /// TimeStepLimit::contact. With the stiffness rule M_c is the softer body's rho c^2, so the
  /// Courant step already covers it; a stiffer K given in the case is caught here.
  void limit_time_step(const Particles<Dim>& p, double cfl, TimeStepVote& vote) const override;

  /// Sum over the contact pairs of E_ij (J), as of the last add_rates.
  double energy() const { return energy_; }
  double potential_energy() const override { return energy_; }
  /// Per interaction, the force (N) body_b exerts on body_a, as of the last add_rates.
  std::span<const Vec<Dim>> interaction_forces() const { return interaction_forces_; }

  /// Per particle, as of the last add_rates (empty before): fields::contact_pressure.
  std::span<const double> particle_pressures() const { return particle_pressure_; }

  /// fields::contact_force, contact_pressure and contact_energy, then the force between each
  /// body pair as the interface "contact(A,B)" (A and B the bodies' names).
  void write_outputs(PackageOutputs<Dim>& out) const override;
  /// The forces, pressures, energies and interactions of the last rates (the next vote reads
  /// the interactions; the result writer the rest). Coulomb friction is velocity-level
  /// (coulomb_friction.hpp): it keeps no history.
  void save_state(StateArchive& archive) const override;
  void restore_state(const StateArchive& archive) override;

 private:
  std::vector<ContactInteraction> interactions_;
  std::vector<int> interaction_of_;  ///< body_count^2: index into interactions_, -1 for none
  std::vector<std::string> body_names_;
  std::size_t body_count_ = 0;
  Kernel<Dim> kernel_;
  std::vector<Vec<Dim>> particle_force_;
  std::vector<double> particle_pressure_;
  std::vector<double> particle_energy_;
  std::vector<Vec<Dim>> interaction_forces_;
  std::vector<int> particle_interaction_;  ///< per particle, the interaction of its last pair, -1
  std::vector<Vec<Dim>> thread_forces_;    ///< threads x interactions, reused every call
  double energy_ = 0.0;
};

extern template class BodyContact<1>;
extern template class BodyContact<2>;
extern template class BodyContact<3>;

}  // namespace shard
