#include "shard/physics/artificial_viscosity.hpp"

#include <stdexcept>
#include <string>

namespace shard {

ArtificialViscosityType artificial_viscosity_type_from_name(std::string_view name) {
  if (name == "none") return ArtificialViscosityType::none;
  if (name == "monaghan") return ArtificialViscosityType::monaghan;
  if (name == "von-neumann-richtmyer") return ArtificialViscosityType::von_neumann_richtmyer;
  throw std::invalid_argument("unknown artificial viscosity '" + std::string(name) +
                              "' (known: none, monaghan, von-neumann-richtmyer)");
}

}  // namespace shard
