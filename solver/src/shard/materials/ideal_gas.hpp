#pragma once
// Ideal gas: p = (gamma - 1) rho e, c = sqrt(gamma p / rho) (e.g. Toro, Riemann Solvers and
// Numerical Methods for Fluid Dynamics, 3rd ed., eqs. 1.22 and 3.6).

#include <cmath>
#include <limits>
#include <stdexcept>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct IdealGasParameters {
  double gamma = 1.4;  ///< ratio of specific heats, > 1
};

class IdealGas final : public EquationOfState {
 public:
  explicit IdealGas(IdealGasParameters parameters) : gamma_(parameters.gamma) {
    if (!(gamma_ > 1.0)) throw std::invalid_argument("ideal gas: gamma must be > 1");
  }
  /// The registry's name, ideal_gas_model().name.
  std::string_view name() const override;
  ThermodynamicState evaluate(double rho, double e) const override {
    const double p = (gamma_ - 1.0) * rho * e;
    const double c = std::sqrt(gamma_ * std::max(p, 0.0) / rho);
    return {p, c};
  }
  double specific_energy_for_pressure(double rho, double p) const override {
    return p / ((gamma_ - 1.0) * rho);
  }
  /// e >= 0: p = (gamma - 1) rho e is a pressure, and c real, only there.
  EosDomain domain() const override { return {0.0, std::numeric_limits<double>::infinity(), 0.0}; }
  double gamma() const { return gamma_; }

 private:
  double gamma_;
};

/// The ideal-gas model of the registry (materials/model_registry.hpp): name, parameters, factory.
const EosDescriptor& ideal_gas_model();

}  // namespace shard
