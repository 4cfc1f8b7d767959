#pragma once
// Von Mises (J2) elastic-plastic solid with linear isotropic hardening:
//
//   Y = Y0 + H eps_p
//
// with H the plastic modulus dY/d eps_p (Simo & Hughes, Computational Inelasticity, 1998,
// ch. 3, with kinematic hardening zero). The radial return of radial_return.hpp gives
// the consistent increment d eps_p = (sigma_trial - Y) / (3 G + H) in one Newton step. A bilinear
// uniaxial curve with Young's modulus E and tangent modulus E_t has
// H = E E_t / (E - E_t) (plastic_modulus_from_tangent).

#include <stdexcept>
#include <string_view>

#include "shard/materials/model_descriptor.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

struct VonMisesParameters {
  double shear_modulus = 0.0;      ///< G, Pa, > 0
  double yield_stress = 0.0;       ///< Y0, Pa, >= 0
  double hardening_modulus = 0.0;  ///< H = dY / d eps_p, Pa, >= 0
};

/// H = E E_t / (E - E_t): the plastic modulus of a bilinear uniaxial stress-strain curve with
/// elastic slope E and tangent (post-yield) slope E_t < E.
inline double plastic_modulus_from_tangent(double E, double E_t) {
  if (!(E_t < E)) throw std::invalid_argument("plastic modulus: tangent modulus must be < E");
  return E * E_t / (E - E_t);
}

class VonMisesStrength final : public StrengthModel {
 public:
  explicit VonMisesStrength(VonMisesParameters parameters) : parameters_(parameters) {
    if (!(parameters_.shear_modulus > 0.0))
      throw std::invalid_argument("von Mises strength: shear_modulus must be > 0");
    if (!(parameters_.yield_stress >= 0.0))
      throw std::invalid_argument("von Mises strength: yield_stress must be >= 0");
    if (!(parameters_.hardening_modulus >= 0.0))
      throw std::invalid_argument("von Mises strength: hardening_modulus must be >= 0");
  }
  /// The registry's name, von_mises_strength_model().name.
  std::string_view name() const override;
  double shear_modulus(const StrengthState&) const override { return parameters_.shear_modulus; }
  double yield_stress(const StrengthState& state) const override {
    return parameters_.yield_stress +
           parameters_.hardening_modulus * state.equivalent_plastic_strain;
  }
  double hardening_modulus(const StrengthState&) const override {
    return parameters_.hardening_modulus;
  }
  const VonMisesParameters& parameters() const { return parameters_; }

 private:
  VonMisesParameters parameters_;
};

/// The von-mises model of the registry (materials/model_registry.hpp): name, parameters, factory.
const StrengthDescriptor& von_mises_strength_model();

}  // namespace shard
