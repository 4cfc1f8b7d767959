#pragma once
// Particle bulk viscosity with a quadratic (von Neumann & Richtmyer 1950, J. Appl. Phys. 21:232)
// and a linear (Landshoff 1955, Los Alamos report LA-1930) term, the form of DYNA3D-type codes
// used with SPH in the reference presentation ("artificial viscosity Q = 2.0, L = 0.2"):
//   q_i = rho_i (Q (h_i div v_i)^2 - L c_i h_i div v_i)   if div v_i < 0, else 0,
// with the particle's smoothing length as the length scale and div v_i = -(drho/dt)_i / rho_i from
// the continuity equation. q_i is added to the pressure in the momentum and energy equations.

namespace shard {

struct VonNeumannRichtmyerViscosity {
  double quadratic = 2.0;  ///< Q
  double linear = 0.2;     ///< L

  double q(double rho, double h, double c, double div_v) const {
    if (div_v >= 0.0) return 0.0;
    const double hd = h * div_v;
    return rho * (quadratic * hd * hd - linear * c * hd);
  }
};

}  // namespace shard
