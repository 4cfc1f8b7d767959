#pragma once
// Grady-Kipp flaw-based tensile damage of brittle solids (Grady & Kipp, "Continuum modelling of
// explosive fracture in oil shale", Int. J. Rock Mech. Min. Sci. 17, 147, 1980), in the particle
// form of Benz & Asphaug ("Impact simulations with fracture. I. Method and tests", Icarus 107,
// 98, 1994; "Simulations of brittle solids using smooth particle hydrodynamics", Comput. Phys.
// Commun. 87, 253, 1995):
//
// Flaws. The number of flaws per unit volume that activate at a tensile strain below eps follows
// Weibull's law n(eps) = k eps^m. A body of volume V is given the flaws j = 1, 2, ... in turn,
// flaw j with the activation threshold
//
//   eps_j = (j / (k V))^(1/m),
//
// each to a particle drawn at random, until every particle holds at least one (B&A 1995,
// section 3.3; about N ln N flaws for N particles). The draw is weighted by the particles'
// volumes m / rho, which is B&A's uniform draw when the volumes are equal.
//
// Activation. The local tensile strain is eps = sigma_t / ((1 - D) E), sigma_t the largest
// principal value of the Cauchy stress (tension positive) and E = 9 K G / (3 K + G) the intact
// Young's modulus, so sigma_t / (1 - D) is the stress on the intact part. A particle's activated
// flaws n_a are those with eps_j <= eps; n_a never decreases.
//
// Growth. Each activated flaw relaxes the stress in a region that grows at the crack speed c_g; in
// d dimensions the relaxed fraction of a particle of radius R_s is D = (n_a c_g t / R_s)^d, so
//
//   d(D^(1/d)) / dt = n_a c_g / R_s,   c_g = 0.4 c_l
//
// (B&A 1994 for one flaw, with the n_a activated flaws adding up as in Schaefer et al., A&A 590,
// A19, 2016),
// c_l = sqrt((K + 4 G / 3) / rho) the longitudinal wave speed and R_s the particle's kernel
// support radius (kappa h). A particle holding n_t flaws of which n_a are active cannot be damaged
// beyond D = n_a / n_t (B&A 1995): a large volume with a single weak flaw does not fail at once.
//
// Effective stress. The solid carries the stress of its intact part: the deviatoric stress
// S = (1 - D) S~ and, in tension, the pressure p = (1 - D) p~ (p~ the EOS's), while compression is
// carried in full (B&A 1994, section 2.3). At D = 1 the particle has failed: S = 0, p >= 0.
// materials/strength_update.hpp and materials/material.hpp apply it; damage/flaw_damage.hpp
// holds the flaws and advances D.
//
// The Weibull constants of a rock come from its strength against strain rate: B&A 1999 (Icarus
// 142, 5) give basalt k = 4e29 cm^-3 = 4e35 m^-3, m = 9.

#include <algorithm>
#include <cmath>

#include "shard/materials/grady_kipp_parameters.hpp"

namespace shard {

/// eps_j = (j / (k V))^(1/m): the activation threshold of the j-th flaw (j >= 1) of a body of
/// volume V (m^3).
inline double flaw_threshold(const GradyKippParameters& model, double j, double V) {
  return std::pow(j / (model.weibull_k * V), 1.0 / model.weibull_m);
}

/// E = 9 K G / (3 K + G), Pa: Young's modulus from the bulk and shear moduli.
inline double youngs_modulus(double K, double G) {
  return 9.0 * K * G / (3.0 * K + G);
}

/// D after a step of dt (s) from D, with n_active of n_total flaws active, crack speed c_g (m/s)
/// and radius R_s (m), in Dim dimensions: D^(1/d) grows by dt n_a c_g / R_s, capped so that
/// D <= n_a / n_t (and D <= 1).
template <int Dim>
double grown_damage(double D, int n_active, int n_total, double c_g, double R_s, double dt) {
  if (n_active <= 0 || D >= 1.0) return D;
  const double root = (Dim == 1 ? D : std::pow(D, 1.0 / Dim)) + dt * n_active * c_g / R_s;
  const double cap = static_cast<double>(n_active) / static_cast<double>(n_total);
  const double grown = Dim == 1 ? root : std::pow(root, static_cast<double>(Dim));
  return std::max(D, std::min({grown, cap, 1.0}));
}

/// A particle with D at or above this has failed (S = 0, no tension): the effective stress
/// S / (1 - D) would be undefined.
inline constexpr double kFailedDamage = 1.0 - 1e-12;

}  // namespace shard
