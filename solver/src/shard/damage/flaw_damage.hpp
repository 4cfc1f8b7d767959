#pragma once
// The flaws of a simulation's brittle particles and the growth of their Grady-Kipp tensile damage
// (damage/grady_kipp_model.hpp): seeds the flaws once, body by body, then after each step
// activates flaws from the local strain, grows D and scales the stress to the intact part.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shard/materials/material.hpp"
#include "shard/particles/field_info.hpp"
#include "shard/particles/particles.hpp"
#include "shard/physics/physics_package.hpp"

namespace shard {

template <int Dim>
class FlawDamage final : public PhysicsPackage<Dim> {
 public:
  /// No material has Grady-Kipp damage: the package does nothing.
  FlawDamage() = default;

  /// Seeds the flaws of every particle whose material has tensile_damage, from the particles'
  /// volumes m / rho now: per body and material, in the order of the particle ids with the
  /// material's seed, so the flaws do not depend on the particle order or the thread count.
  /// support_radius: kappa, the kernel's support in units of h (R_s = kappa h). Throws
  /// std::invalid_argument for parameters that fail GradyKippParameters::validate() or a material
  /// with tensile damage and no strength model (E needs G).
  FlawDamage(const std::vector<Material>& materials, const Particles<Dim>& particles,
             double support_radius);

  bool active() const { return active_; }

  /// After a step of length dt, from the stress at its end: activates the flaws the local strain
  /// reaches, grows D (tensile_damage) and scales S, a tensile p and sigma_eq by
  /// (1 - D_new) / (1 - D_old); a particle that reaches D = 1 keeps no shear and no tension. In
  /// parallel, without allocating.
  void advance(const std::vector<Material>& materials, Particles<Dim>& particles, double dt) const;
  /// advance() with the materials the flaws were seeded for.
  void end_step(Particles<Dim>& particles, double t, double dt) override;

  /// The activation thresholds of particle i's flaws, ascending (empty: not brittle).
  std::span<const double> thresholds(std::size_t i) const;

  /// Follows a reorder of the particles: new particle k is old particle new_to_old[k].
  void on_reorder(std::span<const std::size_t> new_to_old) override;
  /// The flaws' thresholds and their rows, in the particles' order (the activated count is a
  /// particle field). The flaws are drawn once, from seeds and ids: no generator state is left.
  void save_state(StateArchive& archive) const override;
  void restore_state(const StateArchive& archive) override;

 private:
  bool active_ = false;
  std::vector<Material> materials_;  ///< those of the constructor (end_step)
  double support_radius_ = 2.0;
  std::vector<std::size_t> offsets_;  ///< CSR rows of thresholds_, one per brittle particle
  std::vector<double> thresholds_;
  std::vector<std::int32_t> row_;  ///< per particle: its row, -1 when not brittle
  std::vector<std::int32_t> row_scratch_;
};

extern template class FlawDamage<1>;
extern template class FlawDamage<2>;
extern template class FlawDamage<3>;

}  // namespace shard
