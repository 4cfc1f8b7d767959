#pragma once
// The artificial viscosity a formulation applies: none, Monaghan's pairwise Pi_ij, or the
// von Neumann-Richtmyer/Landshoff particle bulk viscosity q_i.

#include <string_view>

#include "shard/core/name_table.hpp"
#include "shard/physics/monaghan_viscosity.hpp"
#include "shard/physics/von_neumann_richtmyer_viscosity.hpp"

namespace shard {

enum class ArtificialViscosityType { none, monaghan, von_neumann_richtmyer };

struct ArtificialViscosity {
  ArtificialViscosityType type = ArtificialViscosityType::monaghan;
  MonaghanViscosity monaghan;
  VonNeumannRichtmyerViscosity von_neumann_richtmyer;
};

/// The case file's names of the viscosities (artificial_viscosity.type).
inline constexpr NameTable<ArtificialViscosityType, 3> kArtificialViscosityNames{{{
    {ArtificialViscosityType::monaghan, "monaghan"},
    {ArtificialViscosityType::von_neumann_richtmyer, "von-neumann-richtmyer"},
    {ArtificialViscosityType::none, "none"},
}}};
static_assert(is_complete(kArtificialViscosityNames, 3));

/// The viscosity named name (kArtificialViscosityNames); throws std::invalid_argument, with the
/// nearest name, otherwise.
ArtificialViscosityType artificial_viscosity_type_from_name(std::string_view name);

}  // namespace shard
