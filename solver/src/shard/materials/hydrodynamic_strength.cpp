#include "shard/materials/hydrodynamic_strength.hpp"

#include <memory>

namespace shard {

const StrengthDescriptor& hydrodynamic_strength_model() {
  static const StrengthDescriptor model{
      "hydrodynamic",
      "hydrodynamic",
      "no deviatoric stress",
      {},
      /*temperature_dependent=*/false,
      [](std::span<const double> values) -> std::shared_ptr<const StrengthModel> {
        (void)values;
        return std::make_shared<HydrodynamicStrength>();
      }};
  return model;
}

std::string_view HydrodynamicStrength::name() const {
  return hydrodynamic_strength_model().name;
}

}  // namespace shard
