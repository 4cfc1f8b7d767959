#include "shard/materials/polynomial_eos.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace shard {

PolynomialEos::PolynomialEos(PolynomialEosParameters parameters) : parameters_(parameters) {
  if (!(parameters_.reference_density > 0.0))
    throw std::invalid_argument("polynomial EOS: reference_density must be > 0");
}

ThermodynamicState PolynomialEos::evaluate(double rho, double e) const {
  const auto& q = parameters_;
  const double rho0 = q.reference_density;
  const double mu = rho / rho0 - 1.0;
  // LS-DYNA: the mu^2 terms act in compression only.
  const double C2 = mu < 0.0 ? 0.0 : q.C2;
  const double C6 = mu < 0.0 ? 0.0 : q.C6;
  const double E = rho0 * e;  // internal energy per unit reference volume
  const double p = q.C0 + mu * (q.C1 + mu * (C2 + mu * q.C3)) + (q.C4 + mu * (q.C5 + mu * C6)) * E;
  const double dp_drho_e =
      (q.C1 + mu * (2.0 * C2 + 3.0 * q.C3 * mu) + (q.C5 + 2.0 * C6 * mu) * E) / rho0;
  const double dp_de = (q.C4 + mu * (q.C5 + mu * C6)) * rho0;
  const double c2 = dp_drho_e + p / (rho * rho) * dp_de;
  return {p, std::sqrt(std::max(c2, 0.0))};
}

double PolynomialEos::specific_energy_for_pressure(double rho, double p) const {
  const auto& q = parameters_;
  const double mu = rho / q.reference_density - 1.0;
  const double C6 = mu < 0.0 ? 0.0 : q.C6;
  const double dp_de = (q.C4 + mu * (q.C5 + mu * C6)) * q.reference_density;
  if (dp_de == 0.0)
    throw std::invalid_argument("polynomial EOS: p does not depend on e at density " +
                                std::to_string(rho) + " kg/m^3 (C4 + C5 mu + C6 mu^2 = 0)");
  return (p - evaluate(rho, 0.0).p) / dp_de;
}

namespace {

// The rows of polynomial.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<PolynomialEosParameters> kPolynomialEosParameters[] = {
    {"C0", "Pa", &PolynomialEosParameters::C0, kAnyValue, "constant term"},
    {"C1", "Pa", &PolynomialEosParameters::C1, kAnyValue, "coefficient of mu"},
    {"C2", "Pa", &PolynomialEosParameters::C2, kAnyValue,
     "coefficient of mu^2 (dropped for mu < 0)"},
    {"C3", "Pa", &PolynomialEosParameters::C3, kAnyValue, "coefficient of mu^3"},
    {"C4", "1", &PolynomialEosParameters::C4, kAnyValue, "coefficient of rho0 e"},
    {"C5", "1", &PolynomialEosParameters::C5, kAnyValue, "coefficient of mu rho0 e"},
    {"C6", "1", &PolynomialEosParameters::C6, kAnyValue,
     "coefficient of mu^2 rho0 e (dropped for mu < 0)"},
};

}  // namespace

const EosDescriptor& polynomial_eos_model() {
  static const EosDescriptor model{
      "polynomial",
      "polynomial",
      "LS-DYNA *EOS_LINEAR_POLYNOMIAL (AUTODYN polynomial, single branch)",
      parameter_table(kPolynomialEosParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values,
         double reference_density) -> std::shared_ptr<const EquationOfState> {
        auto parameters = parameters_from(kPolynomialEosParameters, values);
        parameters.reference_density = reference_density;
        return std::make_shared<PolynomialEos>(parameters);
      }};
  return model;
}

std::string_view PolynomialEos::name() const {
  return polynomial_eos_model().name;
}

}  // namespace shard
