#pragma once
// Mie-Grueneisen equation of state with a linear shock-velocity / particle-velocity Hugoniot
// Us = c0 + s up as its reference curve, and Gamma rho = Gamma0 rho0 (Steinberg, Equation of State
// and Strength Properties of Selected Materials, UCRL-MA-106439, 1996, with S2 = S3 = 0 and
// a = 0; the same form as LS-DYNA *EOS_GRUNEISEN; Meyers, Dynamic Behavior of Materials, 1994,
// ch. 4 for the derivation). With mu = rho / rho0 - 1:
//
//   Hugoniot:      p_H = rho0 c0^2 mu (1 + mu) / (1 - (s - 1) mu)^2,
//                  e_H = p_H (1/rho0 - 1/rho) / 2                     (Rankine-Hugoniot, from p=0)
//   compression:   p = p_H + Gamma0 rho0 (e - e_H)
//                    = rho0 c0^2 mu (1 + (1 - Gamma0/2) mu) / (1 - (s - 1) mu)^2 + Gamma0 rho0 e
//   tension:       p = rho0 c0^2 mu + Gamma0 rho0 e                   (mu < 0, as LS-DYNA)
//
// Both branches have p(rho0, 0) = 0 and dp/drho|_e = c0^2 at mu = 0. The sound speed comes from
// the isentropic derivative c^2 = dp/drho|_e + p / rho^2 dp/de with dp/de = Gamma0 rho0 and, in
// compression, dp/drho|_e = c0^2 [(1 + 2 a mu) D + 2 (s - 1) mu (1 + a mu)] / D^3 with
// a = 1 - Gamma0/2 and D = 1 - (s - 1) mu; c is set to 0 where c^2 < 0 (deep tension).
// The Hugoniot has a limiting compression rho / rho0 = s / (s - 1) (D = 0); evaluate throws
// std::domain_error at or beyond it.

#include <string_view>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct MieGruneisenParameters {
  double reference_density = 0.0;  ///< rho0, kg/m^3, > 0
  double c0 = 0.0;                 ///< bulk sound speed, intercept of Us(up), m/s, > 0
  double s = 0.0;                  ///< slope dUs/dup, 1, >= 0
  double gamma0 = 0.0;             ///< Grueneisen coefficient at rho0, 1, >= 0
};

class MieGruneisenEos final : public EquationOfState {
 public:
  /// Throws std::invalid_argument unless rho0 > 0, c0 > 0, s >= 0 and Gamma0 >= 0.
  explicit MieGruneisenEos(MieGruneisenParameters parameters);
  /// The registry's name, mie_gruneisen_eos_model().name.
  std::string_view name() const override;
  ThermodynamicState evaluate(double rho, double e) const override;
  /// e = (p - p(rho, 0)) / (Gamma0 rho0); throws std::invalid_argument when Gamma0 = 0.
  double specific_energy_for_pressure(double rho, double p) const override;

  /// p_H(rho) on the reference Hugoniot (compression, rho >= rho0).
  double hugoniot_pressure(double rho) const;
  /// e_H(rho) = p_H (1/rho0 - 1/rho) / 2 on the reference Hugoniot (compression, rho >= rho0).
  double hugoniot_energy(double rho) const;
  const MieGruneisenParameters& parameters() const { return parameters_; }

 private:
  double denominator(double mu) const;  // D = 1 - (s - 1) mu; throws at or past D = 0
  MieGruneisenParameters parameters_;
};

/// The mie-gruneisen model of the registry (materials/model_registry.hpp): name, parameters,
/// factory.
const EosDescriptor& mie_gruneisen_eos_model();

}  // namespace shard
