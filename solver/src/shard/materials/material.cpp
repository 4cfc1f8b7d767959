#include "shard/materials/material.hpp"

namespace shard {

template <int Dim>
void update_thermodynamic_state(const std::vector<Material>& materials, Particles<Dim>& particles) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const auto state =
        materials[particles.material[i]].eos->evaluate(particles.rho[i], particles.e[i]);
    particles.p[i] = state.p;
    particles.c[i] = state.c;
  }
}

template void update_thermodynamic_state(const std::vector<Material>&, Particles<1>&);
template void update_thermodynamic_state(const std::vector<Material>&, Particles<2>&);
template void update_thermodynamic_state(const std::vector<Material>&, Particles<3>&);

}  // namespace shard
