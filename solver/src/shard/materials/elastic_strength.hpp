#pragma once
// Linear elastic shear response: S_dot = 2 G D' (Hooke's law in rate form, with the Jaumann rate of
// deviatoric_stress.hpp); the material never yields (Y = +infinity). With the linear EOS
// (K = rho0 c0^2) it is the elastic solid of Gray, Monaghan & Swift (2001).

#include <limits>
#include <stdexcept>
#include <string_view>

#include "shard/materials/model_descriptor.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

struct ElasticParameters {
  double shear_modulus = 0.0;  ///< G, Pa, > 0
};

class ElasticStrength final : public StrengthModel {
 public:
  explicit ElasticStrength(ElasticParameters parameters) : parameters_(parameters) {
    if (!(parameters_.shear_modulus > 0.0))
      throw std::invalid_argument("elastic strength: shear_modulus must be > 0");
  }
  /// The registry's name, elastic_strength_model().name.
  std::string_view name() const override;
  double shear_modulus(const StrengthState&) const override { return parameters_.shear_modulus; }
  double yield_stress(const StrengthState&) const override {
    return std::numeric_limits<double>::infinity();
  }
  double hardening_modulus(const StrengthState&) const override { return 0.0; }
  const ElasticParameters& parameters() const { return parameters_; }

 private:
  ElasticParameters parameters_;
};

/// The elastic model of the registry (materials/model_registry.hpp): name, parameters, factory.
const StrengthDescriptor& elastic_strength_model();

}  // namespace shard
