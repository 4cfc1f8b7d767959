#include "shard/materials/polynomial_eos.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace shard
