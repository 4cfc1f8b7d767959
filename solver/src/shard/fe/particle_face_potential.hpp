#pragma once
// The penalty potential between an SPH particle and an FE surface (docs/solver.md, "SPH-FE
// contact"), the particle-particle contact potential of contact/contact_potential.hpp (Campbell,
// Vignjevic & Libersky 2000; Vignjevic, De Vuyst & Campbell 2006) with the face as a mirror: a
// particle i at the signed distance d from the face meets its mirror image, of its own volume
// V_i, at r = 2 d. Half the pair's energy is the particle's:
//   E(d) = V_i^2 K W(dp) (W(2 d) / W(dp))^n / 2,
// and the force on the particle, along the face's outward direction,
//   f(d) = -dE/dd = V_i^2 p_c(2 d) |W'(2 d)|,   p_c(r) = K n (W(r) / W(dp))^(n-1),
// is the pair force F_ij of the particle-particle contact with its mirror. So a particle at
// d = dp / 2 (the face where its own surface is) carries the pressure a particle of the other
// body one spacing away would give it, and the stiffness rule of contact_interaction.hpp holds
// unchanged: the mirror's distance changes twice as fast as d while the particle alone moves,
// which is what the pair's reduced mass gives two particles.
// The kernel's force vanishes at r = 0 (W'(0) = 0): below the distance d* where f peaks (found
// once for the kernel and h_c) the force grows on linearly, f = f* + (f* / d*) (d* - d), and the
// energy is its integral, E = E* + f* (d* - d) + (f* / d*) (d* - d)^2 / 2, for 0 <= d < d* and
// behind the face (d < 0, a penetrated particle): so the force never weakens as the particle
// goes deeper. Both pieces are functions of d alone, so the contact is conservative.

#include <algorithm>
#include <cmath>

#include "shard/contact/contact_potential.hpp"
#include "shard/kernels/kernel.hpp"

namespace shard {

class ParticleFacePotential {
 public:
  ParticleFacePotential() = default;
  /// The potential of stiffness potential.stiffness and exponent potential.exponent, with
  /// W(dp) = potential.kernel_at_dp for the kernel at smoothing length h (m).
  ParticleFacePotential(ContactPotential potential, Kernel<3> kernel, double smoothing_length)
      : potential_(potential), kernel_(kernel), h_(smoothing_length) {
    // d*: the maximum of f over r = 2 d in (0, kappa h), by sampling and a golden-section
    // refinement (f rises from 0 at r = 0 and falls to 0 at kappa h).
    const double r_max = Kernel<3>::support() * h_;
    constexpr int samples = 400;
    int best = 1;
    for (int k = 1; k < samples; ++k)
      if (mirror_force(r_max * k / samples) > mirror_force(r_max * best / samples)) best = k;
    double a = r_max * (best - 1) / samples, b = r_max * (best + 1) / samples;
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int k = 0; k < 60; ++k) {
      const double c = b - golden * (b - a), d = a + golden * (b - a);
      if (mirror_force(c) > mirror_force(d))
        b = d;
      else
        a = c;
    }
    peak_distance_ = 0.25 * (a + b);
    peak_force_ = mirror_force(2.0 * peak_distance_);
    peak_energy_ = mirror_energy(2.0 * peak_distance_);
    slope_ = peak_force_ / peak_distance_;
  }

  /// The largest distance of a face at which the particle feels it, kappa h / 2, m.
  double reach() const { return 0.5 * Kernel<3>::support() * h_; }
  /// d*, m.
  double peak_distance() const { return peak_distance_; }
  /// f(d) / V_i^2, N/m^6, at the signed distance d (m; negative behind the face).
  double force_density(double d) const {
    if (d >= peak_distance_) return mirror_force(2.0 * d);
    return peak_force_ + slope_ * (peak_distance_ - d);
  }
  /// E(d) / V_i^2, J/m^6.
  double energy_density(double d) const {
    if (d >= peak_distance_) return mirror_energy(2.0 * d);
    const double depth = peak_distance_ - d;
    return peak_energy_ + depth * (peak_force_ + 0.5 * slope_ * depth);
  }
  /// -df/dd / V_i^2, N/m^7, the contact's stiffness at d (for the time step): f* / d* on the
  /// linear piece, a central difference over 1e-3 h on the kernel's (0 where f falls with d).
  double stiffness_density(double d) const {
    if (d < peak_distance_) return slope_;
    const double delta = 1e-3 * h_;
    return std::max(0.0, (force_density(d - delta) - force_density(d + delta)) / (2.0 * delta));
  }

 private:
  /// p_c(r) |W'(r)|, N/m^6.
  double mirror_force(double r) const {
    const double w = kernel_.value(r, h_);
    return w > 0.0 ? potential_.pair_pressure(w) * -kernel_.derivative(r, h_) : 0.0;
  }
  /// K W(dp) (W(r) / W(dp))^n / 2, J/m^6.
  double mirror_energy(double r) const {
    return 0.5 * potential_.pair_energy_density(kernel_.value(r, h_));
  }

  ContactPotential potential_;
  Kernel<3> kernel_;
  double h_ = 0.0;
  double peak_distance_ = 0.0, peak_force_ = 0.0, peak_energy_ = 0.0, slope_ = 0.0;
};

}  // namespace shard
