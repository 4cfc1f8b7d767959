#include "shard/materials/ideal_gas.hpp"

#include <limits>
#include <memory>

namespace shard {
namespace {

constexpr ParameterBounds kAboveOne{1.0, std::numeric_limits<double>::infinity(), true};

// The rows of ideal_gas.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<IdealGasParameters> kIdealGasParameters[] = {
    {"gamma", "1", &IdealGasParameters::gamma, kAboveOne, "ratio of specific heats"},
};

}  // namespace

const EosDescriptor& ideal_gas_model() {
  static const EosDescriptor model{
      "ideal-gas",
      "ideal_gas",
      "Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, eq. 1.22",
      parameter_table(kIdealGasParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values,
         double reference_density) -> std::shared_ptr<const EquationOfState> {
        (void)reference_density;  // an ideal gas has no reference state
        return std::make_shared<IdealGas>(parameters_from(kIdealGasParameters, values));
      }};
  return model;
}

std::string_view IdealGas::name() const {
  return ideal_gas_model().name;
}

}  // namespace shard
