#include "shard/materials/von_mises_strength.hpp"

#include <memory>

namespace shard {
namespace {

// The rows of von_mises.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<VonMisesParameters> kVonMisesStrengthParameters[] = {
    {"shear_modulus", "Pa", &VonMisesParameters::shear_modulus, kPositive, "G, the shear modulus"},
    {"yield_stress", "Pa", &VonMisesParameters::yield_stress, kNonNegative,
     "Y0, the initial yield stress"},
    {"hardening_modulus", "Pa", &VonMisesParameters::hardening_modulus, kNonNegative,
     "H = dY / d eps_p, the linear hardening modulus"},
};

}  // namespace

const StrengthDescriptor& von_mises_strength_model() {
  static const StrengthDescriptor model{
      "von-mises",
      "von_mises",
      "Simo & Hughes 1998, ch. 3",
      parameter_table(kVonMisesStrengthParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values) -> std::shared_ptr<const StrengthModel> {
        return std::make_shared<VonMisesStrength>(
            parameters_from(kVonMisesStrengthParameters, values));
      }};
  return model;
}

std::string_view VonMisesStrength::name() const {
  return von_mises_strength_model().name;
}

}  // namespace shard
