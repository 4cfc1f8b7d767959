#pragma once
// Steinberg-Guinan strength (Steinberg, Cochran & Guinan, "A constitutive model for metals
// applicable at high-strain rate", J. Appl. Phys. 51 (1980) 1498-1504, with its melt law;
// parameters in Steinberg, UCRL-MA-106439, 1996). Rate independent; with eta = rho / rho0:
//
//   G = G0 [1 + A p eta^(-1/3) - B (T - 300 K)]
//   Y = Y0 [1 + beta (eps_p + eps_i)]^n [1 + A p eta^(-1/3) - B (T - 300 K)],
//       with Y0 [1 + beta (eps_p + eps_i)]^n <= Y_max
//   T_m = T_m0 exp(2 a (1 - 1/eta)) eta^(2 (Gamma0 - a - 1/3))
//
// A = G'_p / G0 and B = -G'_T / G0. G and Y are 0 at T >= T_m (melt) and the bracket is floored
// at 0 (a very hot or strongly tensile state has no strength rather than a negative one).

#include <string_view>

#include "shard/materials/model_descriptor.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

struct SteinbergGuinanParameters {
  double G0 = 0.0;                       ///< shear modulus at the reference state, Pa, > 0
  double Y0 = 0.0;                       ///< yield stress at the reference state, Pa, >= 0
  double Y_max = 0.0;                    ///< work-hardening cap of Y0 [...]^n, Pa, >= Y0
  double beta = 0.0;                     ///< hardening constant, 1, >= 0
  double n = 0.0;                        ///< hardening exponent, 1, >= 0
  double initial_plastic_strain = 0.0;   ///< eps_i, 1, >= 0
  double A = 0.0;                        ///< G'_p / G0, 1/Pa
  double B = 0.0;                        ///< -G'_T / G0, 1/K
  double melt_temperature = 0.0;         ///< T_m0, K, > 0
  double gamma0 = 0.0;                   ///< Grueneisen Gamma0 of the melt law, 1
  double a = 0.0;                        ///< coefficient of the volume dependence of Gamma, 1
  double reference_temperature = 300.0;  ///< the 300 K of the model, K
};

class SteinbergGuinanStrength final : public StrengthModel {
 public:
  /// Throws std::invalid_argument when a parameter is outside the range its comment gives.
  explicit SteinbergGuinanStrength(SteinbergGuinanParameters parameters);
  /// The registry's name, steinberg_guinan_strength_model().name.
  std::string_view name() const override;
  double shear_modulus(const StrengthState& state) const override;
  double yield_stress(const StrengthState& state) const override;
  /// dY/d eps_p = Y0 n beta [1 + beta (eps_p + eps_i)]^(n-1) [bracket]; 0 where Y is at Y_max.
  double hardening_modulus(const StrengthState& state) const override;
  /// T_m(eta) of the melt law.
  double melt_temperature(double compression) const;
  /// The bracket 1 + A p eta^(-1/3) - B (T - 300 K), floored at 0; 0 at or above T_m.
  double modulus_factor(const StrengthState& state) const;
  const SteinbergGuinanParameters& parameters() const { return parameters_; }

 private:
  SteinbergGuinanParameters parameters_;
};

/// The steinberg-guinan model of the registry (materials/model_registry.hpp): name, parameters,
/// factory.
const StrengthDescriptor& steinberg_guinan_strength_model();

}  // namespace shard
