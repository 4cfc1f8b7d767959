#pragma once
// Jones-Wilkins-Lee equation of state of the detonation products of a high explosive (Lee, Hornig
// & Kury, Adiabatic expansion of high explosive detonation products, UCRL-50422, 1968; Dobratz &
// Crawford, LLNL Explosives Handbook, UCRL-52997 change 2, 1985; the form of LS-DYNA
// *EOS_JWL and of Menikoff, JWL equation of state, LA-UR-15-29536, eq. 1). With the relative volume
// V = rho0 / rho and the specific internal energy e (J/kg):
//
//   p = A (1 - omega / (R1 V)) exp(-R1 V) + B (1 - omega / (R2 V)) exp(-R2 V) + omega rho e
//
// The sources write the last term omega E / V with E = rho0 e the energy per unit initial volume;
// omega rho e is the same term. E0, the detonation energy, is given per unit initial volume (J/m^3)
// as the sources tabulate it; the products of the unreacted explosive start at e = E0 / rho0
// (initial_specific_energy). As V grows the exponentials vanish and p -> omega rho e, the ideal gas
// with gamma = 1 + omega.
//
// Sound speed: c^2 = dp/drho|_e + p / rho^2 dp/de with dp/de = omega rho and, from dV/drho =
// -V/rho,
//
//   dp/drho|_e = omega e - (V / rho) sum_i A_i exp(-R_i V) (omega / (R_i V^2) + omega / V - R_i),
//
// (A_1 = A, A_2 = B); c = 0 where that c^2 < 0.
//
// Programmed burn is not part of this model: materials/programmed_burn.hpp lights the explosive
// behind a prescribed front, and the burn fraction F in [0, 1] multiplies p (p = F p_JWL).
//
// chapman_jouguet_state() gives the CJ point of these parameters: the state on the products'
// Hugoniot from the unreacted explosive (rho0, e = E0 / rho0, p = 0),
//   e = E0 / rho0 + p (1/rho0 - 1/rho) / 2,
// where the Rayleigh line p = rho0 D^2 (1 - V) touches it, i.e. where D^2 = p / (rho0 (1 - V))
// is smallest (Fickett & Davis, Detonation, 1979, ch. 2); there the flow behind the front is sonic,
// c = D V.

#include <string_view>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct JwlParameters {
  double reference_density = 0.0;  ///< rho0 of the unreacted explosive, kg/m^3, > 0
  double A = 0.0;                  ///< Pa
  double B = 0.0;                  ///< Pa
  double R1 = 0.0;                 ///< 1, > 0
  double R2 = 0.0;                 ///< 1, > 0
  double omega = 0.0;              ///< Grueneisen coefficient of the products, 1, > 0
  double E0 = 0.0;                 ///< detonation energy per unit initial volume, J/m^3, >= 0
};

/// The Chapman-Jouguet state of a JWL product EOS.
struct ChapmanJouguetState {
  double relative_volume;  ///< V_CJ = rho0 / rho_CJ, 1
  double density;          ///< rho_CJ, kg/m^3
  double specific_energy;  ///< e_CJ, J/kg
  double pressure;         ///< p_CJ, Pa
  double velocity;         ///< detonation velocity D_CJ, m/s
};

class JwlEos final : public EquationOfState {
 public:
  /// Throws std::invalid_argument unless rho0 > 0, R1 > 0, R2 > 0, omega > 0 and E0 >= 0.
  explicit JwlEos(JwlParameters parameters);
  /// The registry's name, jwl_eos_model().name.
  std::string_view name() const override;
  ThermodynamicState evaluate(double rho, double e) const override;
  /// e = (p - p(rho, 0)) / (omega rho).
  double specific_energy_for_pressure(double rho, double p) const override;

  /// E0 / rho0, J/kg: the specific energy the products of the unreacted explosive start with.
  double initial_specific_energy() const;
  /// The Chapman-Jouguet point (see above), found by golden-section search for the minimum of
  /// D^2(V) on 0.3 <= V <= 0.999 to 1e-12 in V; throws std::domain_error when E0 = 0 (no
  /// detonation) or the minimum lies on the edge of that interval.
  ChapmanJouguetState chapman_jouguet_state() const;
  const JwlParameters& parameters() const { return parameters_; }

 private:
  double pressure_at_zero_energy(double V) const;  // the two exponential terms
  JwlParameters parameters_;
};

/// The jwl model of the registry (materials/model_registry.hpp): name, parameters, factory.
const EosDescriptor& jwl_eos_model();

}  // namespace shard
