#include "shard/physics/artificial_viscosity.hpp"

namespace shard {

ArtificialViscosityType artificial_viscosity_type_from_name(std::string_view name) {
  return kArtificialViscosityNames.parse(name, "artificial viscosity");
}

}  // namespace shard
