#pragma once
// Hydrodynamic (no strength): G = 0 and Y = 0, so the deviatoric stress stays zero and the
// stress is the pressure alone (fluids, and solids far above their strength).

#include <string_view>

#include "shard/materials/model_descriptor.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

class HydrodynamicStrength final : public StrengthModel {
 public:
  /// The registry's name, hydrodynamic_strength_model().name.
  std::string_view name() const override;
  double shear_modulus(const StrengthState&) const override { return 0.0; }
  double yield_stress(const StrengthState&) const override { return 0.0; }
  double hardening_modulus(const StrengthState&) const override { return 0.0; }
};

/// The hydrodynamic model of the registry (materials/model_registry.hpp): name, parameters,
/// factory.
const StrengthDescriptor& hydrodynamic_strength_model();

}  // namespace shard
