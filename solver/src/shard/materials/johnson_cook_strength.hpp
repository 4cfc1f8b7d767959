#pragma once
// Johnson-Cook strength (Johnson & Cook, "A constitutive model and data for metals subjected to
// large strains, high strain rates and high temperatures", Proc. 7th Int. Symp. Ballistics, The
// Hague, 1983):
//
//   Y = (A + B eps_p^n) (1 + C ln eps_dot*) (1 - T*^m),
//   eps_dot* = eps_dot_p / eps_dot_0,   T* = (T - T_r) / (T_m - T_r)
//
// Conventions taken here: eps_dot* is floored at 1 (no softening below the reference rate, as
// LS-DYNA *MAT_015 and Uintah do), the thermal factor is 1 for T <= T_r, and the material has
// melted (Y = 0) for T >= T_m. The plastic strain rate is read from the state (the caller sets it
// from the previous step, d eps_p / dt); the temperature comes from plastic work
// (plastic_heating.hpp, Taylor-Quinney factor 0.9 by default). G is constant.

#include <string_view>

#include "shard/materials/model_descriptor.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

struct JohnsonCookParameters {
  double shear_modulus = 0.0;          ///< G, Pa, > 0
  double A = 0.0;                      ///< yield stress at eps_p = 0, Pa, >= 0
  double B = 0.0;                      ///< hardening coefficient, Pa, >= 0
  double n = 1.0;                      ///< hardening exponent, 1, > 0
  double C = 0.0;                      ///< strain-rate coefficient, 1, >= 0
  double m = 1.0;                      ///< thermal-softening exponent, 1, > 0
  double reference_strain_rate = 1.0;  ///< eps_dot_0, 1/s, > 0
  double room_temperature = 298.0;     ///< T_r, K
  double melt_temperature = 0.0;       ///< T_m, K, > T_r
};

class JohnsonCookStrength final : public StrengthModel {
 public:
  /// Throws std::invalid_argument when a parameter is outside the range its comment gives.
  explicit JohnsonCookStrength(JohnsonCookParameters parameters);
  /// The registry's name, johnson_cook_strength_model().name.
  std::string_view name() const override;
  double shear_modulus(const StrengthState&) const override { return parameters_.shear_modulus; }
  double yield_stress(const StrengthState& state) const override;
  /// dY/d eps_p = B n eps_p^(n-1) (1 + C ln eps_dot*) (1 - T*^m); +infinity at eps_p = 0 if n < 1.
  double hardening_modulus(const StrengthState& state) const override;
  /// (1 + C ln max(eps_dot*, 1)).
  double rate_factor(double plastic_strain_rate) const;
  /// (1 - T*^m), 1 for T <= T_r, 0 for T >= T_m.
  double thermal_factor(double temperature) const;
  const JohnsonCookParameters& parameters() const { return parameters_; }

 private:
  JohnsonCookParameters parameters_;
};

/// The johnson-cook model of the registry (materials/model_registry.hpp): name, parameters,
/// factory.
const StrengthDescriptor& johnson_cook_strength_model();

}  // namespace shard
