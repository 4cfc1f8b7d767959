#pragma once
// Temperature rise from plastic work: a fraction chi (the Taylor-Quinney coefficient) of the
// plastic work per unit volume sigma_eq d eps_p becomes heat (Taylor & Quinney, Proc. R. Soc.
// Lond. A 143, 1934, 307-326; chi = 0.9 is the usual choice for metals):
//
//   dT = chi sigma_eq d eps_p / (rho c_p)
//
// Adiabatic: no conduction over the duration of an impact.

#include <stdexcept>

namespace shard {

struct PlasticHeatingParameters {
  double specific_heat = 0.0;   ///< c_p, J/(kg K), > 0
  double taylor_quinney = 0.9;  ///< chi, 1, in [0, 1]
};

/// dT = chi sigma_eq d eps_p / (rho c_p), K; sigma_eq in Pa, rho in kg/m^3.
inline double plastic_heating_temperature_increment(const PlasticHeatingParameters& parameters,
                                                    double sigma_eq, double d_eps_p, double rho) {
  if (!(parameters.specific_heat > 0.0))
    throw std::invalid_argument("plastic heating: specific_heat must be > 0");
  if (!(parameters.taylor_quinney >= 0.0 && parameters.taylor_quinney <= 1.0))
    throw std::invalid_argument("plastic heating: taylor_quinney must be in [0, 1]");
  if (!(rho > 0.0)) throw std::invalid_argument("plastic heating: density must be > 0");
  return parameters.taylor_quinney * sigma_eq * d_eps_p / (rho * parameters.specific_heat);
}

}  // namespace shard
