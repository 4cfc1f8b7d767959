#pragma once
// A material: an equation of state and, for a solid, a strength model with the parameters of its
// thermal state; and the table-wide updates of the particles' thermodynamic state.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/grady_kipp_parameters.hpp"
#include "shard/materials/johnson_cook_failure.hpp"
#include "shard/materials/pair_damage_parameters.hpp"
#include "shard/materials/plastic_heating.hpp"
#include "shard/materials/strength_model.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

struct Material {
  std::string name;
  std::shared_ptr<const EquationOfState> eos;
  /// Null for a fluid (no deviatoric stress).
  std::shared_ptr<const StrengthModel> strength = nullptr;
  double reference_density = 0.0;  ///< rho0, kg/m^3: compression eta = rho / rho0
  /// p_min, Pa (<= 0): the pressure of the EOS is cut off below it, p = max(p_EOS, p_min): the
  /// material cavitates instead of carrying a tension beyond -p_min, as a liquid does (the
  /// pressure cut-off of hydrocodes' fluid models, e.g. LS-DYNA's *MAT_NULL PC, used for water
  /// and bird substitutes; docs/materials.md). -infinity: the EOS's tension is kept.
  double minimum_pressure = -std::numeric_limits<double>::infinity();
  PlasticHeatingParameters heating{};  ///< c_p = 0: no plastic heating
  /// Inter-particle damage of the bonds between particles of this material (damage/
  /// pair_damage.hpp); none: the bonds never break.
  std::optional<PairDamageModel> pair_damage{};
  /// Johnson-Cook fracture of a solid's particles (johnson_cook_failure.hpp); none: they never
  /// fail.
  std::optional<JohnsonCookFailureParameters> failure{};
  /// Grady-Kipp flaw-based tensile damage of a brittle solid (damage/grady_kipp_model.hpp); none:
  /// no tensile damage.
  std::optional<GradyKippParameters> tensile_damage{};
};

/// 1 - D_t: the intact fraction of particle i, which carries its shear and its tension
/// (damage/grady_kipp_model.hpp, "Effective stress").
template <int Dim>
double intact_fraction(const Particles<Dim>& particles, std::size_t i) {
  return 1.0 - particles.D_t[i];
}

/// Whether particle i has failed (Johnson-Cook D_f >= 1 or Grady-Kipp D_t = 1): it keeps carrying
/// compression, but no shear and no tension.
template <int Dim>
bool has_failed(const Particles<Dim>& particles, std::size_t i) {
  return particles.D_f[i] >= 1.0 || particles.D_t[i] >= 1.0;
}

/// Whether any material has a strength model (the formulations then compute grad v).
bool has_strength(const std::vector<Material>& materials);

/// The strength model's view of particle i of a material.
template <int Dim>
StrengthState strength_state(const Material& material, const Particles<Dim>& particles,
                             std::size_t i);

/// Sets p and c of every particle from its material's EOS at its current rho and e (a failed
/// particle carries no tension: p >= 0, and a damaged one carries (1 - D_t) of a tension; p times
/// the burn fraction F for an explosive a detonation lights: materials/programmed_burn.hpp); for a
/// solid, c is the longitudinal wave speed sqrt(c_bulk^2 + 4 G / (3 rho)) (the signal speed of the
/// time step and the viscosity) and sigma_eq the von Mises stress of S.
template <int Dim>
void update_thermodynamic_state(const std::vector<Material>& materials, Particles<Dim>& particles);

}  // namespace shard
