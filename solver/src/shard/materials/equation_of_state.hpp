#pragma once
// An equation of state: pressure and sound speed from density and specific internal energy.

#include <limits>
#include <string_view>

namespace shard {

/// The states an equation of state describes: rho_min < rho < rho_max and e >= e_min. Outside,
/// its p and c mean nothing (an ideal gas below e = 0 has a negative pressure and no sound
/// speed), and the run's guard stops the run (simulation/run_guards.hpp).
struct EosDomain {
  double rho_min = 0.0;                                      ///< kg/m^3, exclusive
  double rho_max = std::numeric_limits<double>::infinity();  ///< kg/m^3, exclusive
  double e_min = -std::numeric_limits<double>::infinity();   ///< J/kg, inclusive
};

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
  /// The states it describes; every density above zero and every energy unless it says less.
  virtual EosDomain domain() const { return {}; }
};

}  // namespace shard
