#pragma once
// A strength model: the shear modulus G and the flow stress Y (the von Mises equivalent stress on
// the yield surface) of a solid as functions of its state. The deviatoric stress update
// (deviatoric_stress.hpp) integrates the elastic trial stress with G and returns it to the yield
// surface Y with radial_return (radial_return.hpp).

#include <cmath>
#include <string_view>

namespace shard {

/// The per-particle state a strength model reads. The caller keeps it up to date: the plastic
/// strain and its rate from the radial return, the temperature from plastic heating
/// (plastic_heating.hpp), density and pressure from the continuity equation and the EOS.
struct StrengthState {
  double equivalent_plastic_strain = 0.0;  ///< eps_p = integral of sqrt(2/3 dE_p : dE_p), 1
  double plastic_strain_rate = 0.0;        ///< d eps_p / dt, 1/s
  double temperature = 298.0;              ///< T, K
  double density = 0.0;                    ///< rho, kg/m^3
  double compression = 1.0;                ///< eta = rho / rho0, 1
  double pressure = 0.0;                   ///< p, Pa (positive in compression)
};

class StrengthModel {
 public:
  virtual ~StrengthModel() = default;
  virtual std::string_view name() const = 0;
  /// G, Pa; 0 for a fluid.
  virtual double shear_modulus(const StrengthState& state) const = 0;
  /// Flow stress Y, Pa: yield when sigma_eq = sqrt(3/2 S:S) reaches it. +infinity for a model that
  /// never yields, 0 for a fluid or a melted solid.
  virtual double yield_stress(const StrengthState& state) const = 0;
  /// dY / d eps_p at the state's rate, temperature and pressure, Pa; >= 0, may be +infinity (a
  /// power law eps_p^n with n < 1 at eps_p = 0). The radial return uses it for its Newton steps.
  virtual double hardening_modulus(const StrengthState& state) const = 0;
};

/// Speed of longitudinal (P) waves in a solid with bulk sound speed c (from the EOS) and shear
/// modulus G: c_L = sqrt(c^2 + 4 G / (3 rho)), i.e. sqrt((K + 4G/3) / rho) with K = rho c^2
/// (docs/validation.md, case C1). The CFL time step of a solid uses it in place of c.
inline double longitudinal_sound_speed(double c, double G, double rho) {
  return std::sqrt(c * c + 4.0 * G / (3.0 * rho));
}

}  // namespace shard
