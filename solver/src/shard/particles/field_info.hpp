#pragma once
// The one declaration of a particle field: its name, symbol, SI unit and meaning. Writers, the XDMF
// sidecar and the ParaView reader take names and units from here (docs/architecture.md, "Particles
// and fields").

#include <string_view>

namespace shard {

/// How a field's components are laid out per particle.
enum class FieldRank {
  scalar,  ///< one value per particle
  vector,  ///< Dim values per particle
  tensor,  ///< Dim x Dim values per particle, column-major
};

struct FieldInfo {
  std::string_view name;         ///< dataset name in result files, e.g. "velocity"
  std::string_view symbol;       ///< symbol in the equations, e.g. "v"
  std::string_view unit;         ///< SI unit, e.g. "m/s"; "1" for dimensionless
  std::string_view description;  ///< one line for docs and `shard info`
  FieldRank rank;
};

/// The fields every particle carries. Physics packages declare their own next to them.
namespace fields {
inline constexpr FieldInfo position{"position", "x", "m", "particle position", FieldRank::vector};
inline constexpr FieldInfo velocity{"velocity", "v", "m/s", "particle velocity", FieldRank::vector};
inline constexpr FieldInfo acceleration{"acceleration", "a", "m/s^2", "rate of velocity",
                                        FieldRank::vector};
inline constexpr FieldInfo mass{"mass", "m", "kg", "particle mass", FieldRank::scalar};
inline constexpr FieldInfo density{"density", "rho", "kg/m^3", "mass density", FieldRank::scalar};
inline constexpr FieldInfo density_rate{"density_rate", "drho/dt", "kg/(m^3 s)",
                                        "rate of density (continuity equation)", FieldRank::scalar};
inline constexpr FieldInfo specific_internal_energy{
    "specific_internal_energy", "e", "J/kg", "internal energy per unit mass", FieldRank::scalar};
inline constexpr FieldInfo energy_rate{"specific_internal_energy_rate", "de/dt", "W/kg",
                                       "rate of specific internal energy", FieldRank::scalar};
inline constexpr FieldInfo pressure{"pressure", "p", "Pa", "pressure from the equation of state",
                                    FieldRank::scalar};
inline constexpr FieldInfo sound_speed{"sound_speed", "c", "m/s", "local speed of sound",
                                       FieldRank::scalar};
inline constexpr FieldInfo smoothing_length{"smoothing_length", "h", "m",
                                            "kernel smoothing length (support radius = kappa h)",
                                            FieldRank::scalar};
inline constexpr FieldInfo smoothing_length_rate{"smoothing_length_rate", "dh/dt", "m/s",
                                                 "rate of smoothing length", FieldRank::scalar};
inline constexpr FieldInfo deviatoric_stress{
    "deviatoric_stress", "S", "Pa", "deviatoric part of the Cauchy stress", FieldRank::tensor};
inline constexpr FieldInfo deviatoric_stress_rate{"deviatoric_stress_rate", "dS/dt", "Pa/s",
                                                  "Jaumann rate of the deviatoric stress",
                                                  FieldRank::tensor};
inline constexpr FieldInfo velocity_gradient{
    "velocity_gradient", "L", "1/s", "velocity gradient L_ab = d v_a / d x_b", FieldRank::tensor};
inline constexpr FieldInfo artificial_viscous_pressure{
    "artificial_viscous_pressure", "q", "Pa",
    "von Neumann-Richtmyer bulk viscosity added to the pressure", FieldRank::scalar};
inline constexpr FieldInfo body{"body", "body", "1", "index of the body the particle belongs to",
                                FieldRank::scalar};
inline constexpr FieldInfo material{"material", "mat", "1", "index of the particle's material",
                                    FieldRank::scalar};
inline constexpr FieldInfo continuum{"continuum", "cont", "1",
                                     "particles of one continuum interact through SPH sums",
                                     FieldRank::scalar};
inline constexpr FieldInfo constraint{"constraint", "bc", "1",
                                      "prescribed-velocity set of the particle, 1-based (0: free; "
                                      "boundaries/prescribed_velocity.hpp)",
                                      FieldRank::scalar};
inline constexpr FieldInfo stress_point{
    "stress_point", "sp", "1",
    "1: a stress particle of the stress-point formulation (density, stress, energy; moves with the "
    "interpolated velocity), 0: a velocity particle or an ordinary one",
    FieldRank::scalar};
inline constexpr FieldInfo id{"id", "id", "1", "particle identifier, stable across reordering",
                              FieldRank::scalar};
}  // namespace fields

}  // namespace shard
