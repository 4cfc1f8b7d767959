#pragma once
// The exact two-wave solution of a symmetric plate impact in uniaxial strain for a material with
// bilinear plasticity and a linear EOS (K (rho/rho0 - 1)) [computed]:
//   - the elastic precursor to the Hugoniot elastic limit: uniaxial strain eps = ln(rho/rho0)
//     (the integral of D) reaches yield at eps_1 = Y0 / (2 G); sigma_1 = K (e^eps_1 - 1) + 2/3 Y0,
//     u_1 from the Rankine-Hugoniot jump sigma_1 eta_1 = rho0 u_1^2 (eta = 1 - rho0 / rho);
//   - the plastic shock to u_2 = V / 2 (identical plates, by symmetry): sigma(eta) =
//     K (rho/rho0 - 1) + 2/3 Y(eps_p), eps_p = 2/3 (eps - eps_1) in uniaxial strain, and the jump
//     (sigma_2 - sigma_1)(eta_2 - eta_1) = rho0 (u_2 - u_1)^2, solved for eta_2 by bisection.
// Speeds are Lagrangian (relative to the material ahead of the wave).

#include <cmath>

#include "shard/materials/material_library.hpp"

namespace shard::testing {

struct TwoWaves {
  double sigma_1 = 0.0, u_1 = 0.0;  ///< Pa, m/s: the Hugoniot elastic limit
  double sigma_2 = 0.0, u_2 = 0.0;  ///< Pa, m/s: the plastic state
  double elastic_speed = 0.0;       ///< m/s, sigma_1 / (rho0 u_1): the precursor's, Lagrangian
  double plastic_speed = 0.0;       ///< m/s, U_L, relative to the material ahead (Lagrangian)
};

/// The two waves of identical plates of `material` (bilinear plasticity: shear_modulus,
/// yield_stress, hardening_modulus; linear EOS: bulk_modulus) meeting at the closing speed V.
inline TwoWaves exact_two_waves(const MaterialPreset& material, double impact_speed) {
  const double rho0 = material.density, K = material.eos.value("bulk_modulus");
  const double G = material.strength.value("shear_modulus"),
               Y0 = material.strength.value("yield_stress");
  const double H = material.strength.value("hardening_modulus");
  TwoWaves w;
  const double eps_1 = Y0 / (2.0 * G), mu_1 = std::exp(eps_1) - 1.0;
  const double eta_1 = 1.0 - 1.0 / (1.0 + mu_1);
  w.sigma_1 = K * mu_1 + 2.0 / 3.0 * Y0;
  w.u_1 = std::sqrt(w.sigma_1 * eta_1 / rho0);
  w.elastic_speed = w.sigma_1 / (rho0 * w.u_1);
  w.u_2 = 0.5 * impact_speed;
  const auto sigma = [&](double eta) {
    const double ratio = 1.0 / (1.0 - eta);
    const double eps_p = 2.0 / 3.0 * (std::log(ratio) - eps_1);
    return K * (ratio - 1.0) + 2.0 / 3.0 * (Y0 + H * eps_p);
  };
  double lo = eta_1, hi = 0.5;
  for (int k = 0; k < 200; ++k) {
    const double eta = 0.5 * (lo + hi);
    const double f = (sigma(eta) - w.sigma_1) * (eta - eta_1) - rho0 * std::pow(w.u_2 - w.u_1, 2);
    (f > 0.0 ? hi : lo) = eta;
  }
  w.sigma_2 = sigma(lo);
  w.plastic_speed = (w.sigma_2 - w.sigma_1) / (rho0 * (w.u_2 - w.u_1));
  return w;
}

}  // namespace shard::testing
