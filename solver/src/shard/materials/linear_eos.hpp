#pragma once
// Linear (bulk modulus) equation of state for nearly incompressible solids and liquids:
//
//   p = K mu,   mu = rho / rho0 - 1,   c = sqrt(K / rho0)
//
// p does not depend on e, so dp/drho|_s = dp/drho|_e = K / rho0 and c is the constant bulk sound
// speed. This is the form of Gray, Monaghan & Swift (2001), Comput. Methods Appl. Mech. Engrg. 190:
// p = c0^2 (rho - rho0) with K = rho0 c0^2 (used for the rubber rings, docs/validation.md, case
// C3).

#include <string_view>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct LinearEosParameters {
  double reference_density = 0.0;  ///< rho0, kg/m^3, > 0
  double bulk_modulus = 0.0;       ///< K, Pa, > 0
};

class LinearEos final : public EquationOfState {
 public:
  /// Throws std::invalid_argument unless rho0 > 0 and K > 0.
  explicit LinearEos(LinearEosParameters parameters);
  /// The registry's name, linear_eos_model().name.
  std::string_view name() const override;
  ThermodynamicState evaluate(double rho, double e) const override;
  /// p does not depend on e: returns 0 when p = K (rho / rho0 - 1) (to 1e-12 K) and throws
  /// std::invalid_argument otherwise, since no e gives another pressure.
  double specific_energy_for_pressure(double rho, double p) const override;
  const LinearEosParameters& parameters() const { return parameters_; }

 private:
  LinearEosParameters parameters_;
  double c0_;
};

/// The linear model of the registry (materials/model_registry.hpp): name, parameters, factory.
const EosDescriptor& linear_eos_model();

}  // namespace shard
