#include "shard/materials/mie_gruneisen_eos.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace shard {

MieGruneisenEos::MieGruneisenEos(MieGruneisenParameters parameters) : parameters_(parameters) {
  if (!(parameters_.reference_density > 0.0))
    throw std::invalid_argument("Mie-Grueneisen EOS: reference_density must be > 0");
  if (!(parameters_.c0 > 0.0)) throw std::invalid_argument("Mie-Grueneisen EOS: c0 must be > 0");
  if (!(parameters_.s >= 0.0)) throw std::invalid_argument("Mie-Grueneisen EOS: s must be >= 0");
  if (!(parameters_.gamma0 >= 0.0))
    throw std::invalid_argument("Mie-Grueneisen EOS: gamma0 must be >= 0");
}

double MieGruneisenEos::denominator(double mu) const {
  const double D = 1.0 - (parameters_.s - 1.0) * mu;
  if (!(D > 0.0))
    throw std::domain_error("Mie-Grueneisen EOS: density " +
                            std::to_string(parameters_.reference_density * (1.0 + mu)) +
                            " kg/m^3 is at or beyond the Hugoniot's limiting compression rho/rho0 "
                            "= s/(s-1) = " +
                            std::to_string(parameters_.s / (parameters_.s - 1.0)));
  return D;
}

ThermodynamicState MieGruneisenEos::evaluate(double rho, double e) const {
  const auto& q = parameters_;
  const double rho0 = q.reference_density;
  const double mu = rho / rho0 - 1.0;
  const double rho0_c0_2 = rho0 * q.c0 * q.c0;
  const double dp_de = q.gamma0 * rho0;
  double p = 0.0;
  double dp_drho_e = 0.0;
  if (mu >= 0.0) {
    const double a = 1.0 - 0.5 * q.gamma0;
    const double D = denominator(mu);
    p = rho0_c0_2 * mu * (1.0 + a * mu) / (D * D) + dp_de * e;
    dp_drho_e = q.c0 * q.c0 * ((1.0 + 2.0 * a * mu) * D + 2.0 * (q.s - 1.0) * mu * (1.0 + a * mu)) /
                (D * D * D);
  } else {
    p = rho0_c0_2 * mu + dp_de * e;
    dp_drho_e = q.c0 * q.c0;
  }
  const double c2 = dp_drho_e + p / (rho * rho) * dp_de;
  return {p, std::sqrt(std::max(c2, 0.0))};
}

double MieGruneisenEos::specific_energy_for_pressure(double rho, double p) const {
  if (parameters_.gamma0 == 0.0)
    throw std::invalid_argument("Mie-Grueneisen EOS: with gamma0 = 0, p does not depend on e");
  return (p - evaluate(rho, 0.0).p) / (parameters_.gamma0 * parameters_.reference_density);
}

double MieGruneisenEos::hugoniot_pressure(double rho) const {
  const auto& q = parameters_;
  const double mu = rho / q.reference_density - 1.0;
  const double D = denominator(mu);
  return q.reference_density * q.c0 * q.c0 * mu * (1.0 + mu) / (D * D);
}

double MieGruneisenEos::hugoniot_energy(double rho) const {
  return 0.5 * hugoniot_pressure(rho) * (1.0 / parameters_.reference_density - 1.0 / rho);
}

namespace {

// The rows of mie_gruneisen.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<MieGruneisenParameters> kMieGruneisenEosParameters[] = {
    {"c0", "m/s", &MieGruneisenParameters::c0, kPositive, "bulk sound speed, intercept of Us(up)"},
    {"s", "1", &MieGruneisenParameters::s, kNonNegative, "slope dUs/dup"},
    {"gamma0", "1", &MieGruneisenParameters::gamma0, kNonNegative,
     "Grueneisen coefficient at rho0"},
};

}  // namespace

const EosDescriptor& mie_gruneisen_eos_model() {
  static const EosDescriptor model{
      "mie-gruneisen",
      "mie_gruneisen",
      "Steinberg 1996 (UCRL-MA-106439) with S2 = S3 = a = 0; LS-DYNA *EOS_GRUNEISEN; Meyers 1994 "
      "ch. 4",
      parameter_table(kMieGruneisenEosParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values,
         double reference_density) -> std::shared_ptr<const EquationOfState> {
        auto parameters = parameters_from(kMieGruneisenEosParameters, values);
        parameters.reference_density = reference_density;
        return std::make_shared<MieGruneisenEos>(parameters);
      }};
  return model;
}

std::string_view MieGruneisenEos::name() const {
  return mie_gruneisen_eos_model().name;
}

}  // namespace shard
