#include "shard/materials/material.hpp"

#include <algorithm>

#include "shard/core/parallel.hpp"
#include "shard/materials/deviatoric_stress.hpp"

namespace shard {

bool has_strength(const std::vector<Material>& materials) {
  return std::any_of(materials.begin(), materials.end(),
                     [](const Material& m) { return m.strength != nullptr; });
}

template <int Dim>
StrengthState strength_state(const Material& material, const Particles<Dim>& p, std::size_t i) {
  StrengthState state;
  state.equivalent_plastic_strain = p.eps_p[i];
  state.plastic_strain_rate = p.eps_p_rate[i];
  state.temperature = p.T[i];
  state.density = p.rho[i];
  state.compression = material.reference_density > 0 ? p.rho[i] / material.reference_density : 1.0;
  state.pressure = p.p[i];
  return state;
}

template <int Dim>
void update_thermodynamic_state(const std::vector<Material>& materials, Particles<Dim>& particles) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    const Material& material = materials[particles.material[i]];
    const auto state = material.eos->evaluate(particles.rho[i], particles.e[i]);
    // A failed particle carries compression only, a damaged one (Grady-Kipp) its intact part of
    // a tension.
    particles.p[i] = has_failed(particles, i) ? std::max(state.p, 0.0)
                     : state.p < 0.0          ? intact_fraction(particles, i) * state.p
                                              : state.p;
    // Cavitation: no tension beyond -p_min (Material::minimum_pressure).
    particles.p[i] = std::max(particles.p[i], material.minimum_pressure);
    // An explosive a detonation lights: p = F p_JWL, c the products' (programmed_burn.hpp).
    if (particles.detonation_velocity[i] > 0.0) particles.p[i] *= particles.burn_fraction[i];
    particles.c[i] = state.c;
    if (material.strength) {
      const double G = material.strength->shear_modulus(strength_state(material, particles, i));
      particles.c[i] = longitudinal_sound_speed(state.c, G, particles.rho[i]);
      particles.sigma_eq[i] = von_mises_stress<Dim>(particles.S[i]);
    }
  }
}

template StrengthState strength_state(const Material&, const Particles<1>&, std::size_t);
template StrengthState strength_state(const Material&, const Particles<2>&, std::size_t);
template StrengthState strength_state(const Material&, const Particles<3>&, std::size_t);
template void update_thermodynamic_state(const std::vector<Material>&, Particles<1>&);
template void update_thermodynamic_state(const std::vector<Material>&, Particles<2>&);
template void update_thermodynamic_state(const std::vector<Material>&, Particles<3>&);

}  // namespace shard
