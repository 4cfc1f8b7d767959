#include "shard/materials/linear_eos.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace shard {

LinearEos::LinearEos(LinearEosParameters parameters) : parameters_(parameters), c0_(0.0) {
  if (!(parameters_.reference_density > 0.0))
    throw std::invalid_argument("linear EOS: reference_density must be > 0");
  if (!(parameters_.bulk_modulus > 0.0))
    throw std::invalid_argument("linear EOS: bulk_modulus must be > 0");
  c0_ = std::sqrt(parameters_.bulk_modulus / parameters_.reference_density);
}

ThermodynamicState LinearEos::evaluate(double rho, double /*e*/) const {
  const double mu = rho / parameters_.reference_density - 1.0;
  return {parameters_.bulk_modulus * mu, c0_};
}

double LinearEos::specific_energy_for_pressure(double rho, double p) const {
  const double p_rho = evaluate(rho, 0.0).p;
  if (std::abs(p - p_rho) > 1e-12 * parameters_.bulk_modulus)
    throw std::invalid_argument("linear EOS: pressure " + std::to_string(p) +
                                " Pa cannot be set at density " + std::to_string(rho) +
                                " kg/m^3: it fixes p = " + std::to_string(p_rho) + " Pa");
  return 0.0;
}

namespace {

// The rows of linear.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<LinearEosParameters> kLinearEosParameters[] = {
    {"bulk_modulus", "Pa", &LinearEosParameters::bulk_modulus, kPositive, "K, the bulk modulus"},
};

}  // namespace

const EosDescriptor& linear_eos_model() {
  static const EosDescriptor model{
      "linear",
      "linear",
      "Gray, Monaghan & Swift 2001 (p = c0^2 (rho - rho0), K = rho0 c0^2)",
      parameter_table(kLinearEosParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values,
         double reference_density) -> std::shared_ptr<const EquationOfState> {
        auto parameters = parameters_from(kLinearEosParameters, values);
        parameters.reference_density = reference_density;
        return std::make_shared<LinearEos>(parameters);
      }};
  return model;
}

std::string_view LinearEos::name() const {
  return linear_eos_model().name;
}

}  // namespace shard
