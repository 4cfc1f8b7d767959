#pragma once
// An equation of state: pressure and sound speed from density and specific internal energy.

#include <string_view>

namespace shard {

struct ThermodynamicState {
  double p;  ///< Pa
  double c;  ///< m/s
};

class EquationOfState {
 public:
  virtual ~EquationOfState() = default;
  virtual std::string_view name() const = 0;
  /// p(rho, e) and c(rho, e); rho in kg/m^3, e in J/kg.
  virtual ThermodynamicState evaluate(double rho, double e) const = 0;
  /// The e that gives pressure p at density rho (to set a body's initial state from p).
  virtual double specific_energy_for_pressure(double rho, double p) const = 0;
};

}  // namespace shard
