#pragma once
// Linear polynomial equation of state (LS-DYNA *EOS_LINEAR_POLYNOMIAL, LS-DYNA Keyword User's
// Manual vol. II, EOS type 1; AUTODYN "Polynomial" EOS in its single-branch form):
//
//   p = C0 + C1 mu + C2 mu^2 + C3 mu^3 + (C4 + C5 mu + C6 mu^2) rho0 e,   mu = rho / rho0 - 1
//
// with rho0 e the internal energy per unit reference volume. As in LS-DYNA, the quadratic terms
// C2 mu^2 and C6 mu^2 are dropped in tension (mu < 0). The sound speed follows from the isentropic
// derivative
//
//   c^2 = dp/drho|_s = dp/drho|_e + p / rho^2 dp/de,
//   dp/drho|_e = (C1 + 2 C2 mu + 3 C3 mu^2 + (C5 + 2 C6 mu) rho0 e) / rho0,
//   dp/de      = (C4 + C5 mu + C6 mu^2) rho0,
//
// and is set to 0 where that c^2 is negative (a state the EOS does not describe as a stable
// medium). With C4 = C5 = gamma - 1 and the others 0 it is the ideal gas; with C1 = K alone it is
// the linear EOS.

#include <string_view>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct PolynomialEosParameters {
  double reference_density = 0.0;  ///< rho0, kg/m^3, > 0
  double C0 = 0.0;                 ///< Pa
  double C1 = 0.0;                 ///< Pa
  double C2 = 0.0;                 ///< Pa
  double C3 = 0.0;                 ///< Pa
  double C4 = 0.0;                 ///< 1
  double C5 = 0.0;                 ///< 1
  double C6 = 0.0;                 ///< 1
};

class PolynomialEos final : public EquationOfState {
 public:
  /// Throws std::invalid_argument unless rho0 > 0.
  explicit PolynomialEos(PolynomialEosParameters parameters);
  /// The registry's name, polynomial_eos_model().name.
  std::string_view name() const override;
  ThermodynamicState evaluate(double rho, double e) const override;
  /// e = (p - p(rho, 0)) / ((C4 + C5 mu + C6 mu^2) rho0); throws std::invalid_argument where p does
  /// not depend on e at this density.
  double specific_energy_for_pressure(double rho, double p) const override;
  const PolynomialEosParameters& parameters() const { return parameters_; }

 private:
  PolynomialEosParameters parameters_;
};

/// The polynomial model of the registry (materials/model_registry.hpp): name, parameters, factory.
const EosDescriptor& polynomial_eos_model();

}  // namespace shard
