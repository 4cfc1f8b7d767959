#pragma once
// The artificial viscosity a formulation applies: none, Monaghan's pairwise Pi_ij, or the
// von Neumann-Richtmyer/Landshoff particle bulk viscosity q_i.

#include <string_view>

#include "shard/physics/monaghan_viscosity.hpp"
#include "shard/physics/von_neumann_richtmyer_viscosity.hpp"

namespace shard {

enum class ArtificialViscosityType { none, monaghan, von_neumann_richtmyer };

struct ArtificialViscosity {
  ArtificialViscosityType type = ArtificialViscosityType::monaghan;
  MonaghanViscosity monaghan;
  VonNeumannRichtmyerViscosity von_neumann_richtmyer;
};

/// "none" | "monaghan" | "von-neumann-richtmyer"; throws std::invalid_argument otherwise.
ArtificialViscosityType artificial_viscosity_type_from_name(std::string_view name);

}  // namespace shard
