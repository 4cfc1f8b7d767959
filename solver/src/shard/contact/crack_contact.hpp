#pragma once
// Crack closure by contact: the penalty force between the particles of a separated pair (a broken
// bond, or a pair across a crack; damage/pair_damage.hpp with closure = contact), so that closed
// cracks carry compression and fragments collide through the contact package's potential rather
// than through the SPH sums.
//
// The pair potential is the body contact's (contact_potential.hpp; Campbell, Vignjevic & Libersky
// 2000), shifted so that its force vanishes at the spacing dp:
//
//   E_ij = V_i V_j K W(dp) [ (w / W(dp))^n - 1 - n (w / W(dp) - 1) ]   for w = W(r_ij) > W(dp),
//   F_ij = -dE_ij / dx_i = -V_i V_j K n [ (w / W(dp))^(n-1) - 1 ] grad_i W(r_ij),
//
// and zero for r_ij >= dp. The unshifted potential pushes with K n already at dp: a bond that
// breaks at the lattice spacing would be thrown apart at once. Shifted, a crack just opened feels
// nothing, a crack pressed shut resists with the stiffness of the stiffness rule
// (contact_interaction.hpp: -dp_c / d(ln r) = M at dp, M the material's rho c^2), and the force
// derives from E_ij, so momentum is conserved exactly and kinetic plus internal plus contact
// energy is constant. The kernel uses the fixed h_c, so E_ij depends on the positions only.
// Per material: dp the mean (m / rho)^(1/Dim), h_c the mean h, M the mean rho c^2 (c the
// longitudinal speed of a solid), all at t = 0, and n = 4. No friction.

#include <cstddef>
#include <vector>

#include "shard/contact/contact_potential.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/materials/material.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/particles/particles.hpp"
#include "shard/physics/physics_package.hpp"

namespace shard {

template <int Dim>
class CrackContact final : public PhysicsPackage<Dim> {
 public:
  /// No material closes cracks by contact.
  CrackContact() = default;

  /// The package of a Simulation: closes the cracks of `damage` (its separated_pairs()); the
  /// potentials are resolved at start(), from the particles as the first rates see them.
  CrackContact(std::vector<Material> materials, KernelType kernel, const PairDamage<Dim>& damage);

  /// Resolves the potential of every material whose pair damage has closure = contact from its
  /// particles now (p, c, h set). Throws std::invalid_argument naming the material when its
  /// particles give rho c^2 = 0.
  CrackContact(const std::vector<Material>& materials, const Particles<Dim>& particles,
               KernelType kernel);

  bool active() const { return !potentials_.empty(); }
  /// Resolves the potentials as the constructor from materials and particles does.
  void start(const Particles<Dim>& particles) override;

  /// Adds the forces of the separated pairs (both entries of each, as PairDamage lists them) to
  /// p.a and sets energy().
  void add_rates(Particles<Dim>& particles, const PairList& separated_pairs);
  /// The same over the separated pairs of the package's pair damage.
  void add_rates(Particles<Dim>& particles, const RateInputs& inputs) override;

  /// Sum over the pairs of E_ij (J; J/m in 2D), as of the last add_rates.
  double energy() const { return energy_; }
  double potential_energy() const override { return energy_; }
  /// The energy of the last rates; the closures are resolved at start() from the model.
  void save_state(StateArchive& archive) const override;
  void restore_state(const StateArchive& archive) override;

  /// h_c of material k's crack contact, m (0 where it has none).
  double smoothing_length(std::size_t material) const;

 private:
  struct Closure {
    ContactPotential potential;
    double smoothing_length = 0.0;  ///< h_c, m
  };
  void resolve(const std::vector<Material>& materials, const Particles<Dim>& particles);

  std::vector<Material> materials_;          ///< until start()
  const PairDamage<Dim>* damage_ = nullptr;  ///< whose separated pairs the package closes
  std::vector<int> closure_of_;              ///< per material: index into potentials_, -1 for none
  std::vector<Closure> potentials_;
  Kernel<Dim> kernel_;
  double energy_ = 0.0;
};

extern template class CrackContact<1>;
extern template class CrackContact<2>;
extern template class CrackContact<3>;

}  // namespace shard
