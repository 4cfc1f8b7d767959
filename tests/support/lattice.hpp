#pragma once
// Small particle sets for unit tests: a regular lattice and a jittered one, with m, rho, h set, and
// stress-point's staggered sets.

#include <random>

#include "shard/particles/particles.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"

namespace shard::testing {

/// A box [0, n dx]^Dim on a cubic lattice of spacing dx, density rho, h = eta dx, every particle
/// in continuum 0, ids 0..N-1.
template <int Dim>
Particles<Dim> lattice_particles(int n, double dx, double eta, double rho = 1.0) {
  const auto fill = fill_box<Dim>(Vec<Dim>::Zero(), Vec<Dim>::Constant(n * dx), dx);
  Particles<Dim> p;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.m[i] = rho * fill.particle_volume;
    p.rho[i] = rho;
    p.h[i] = eta * dx;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

/// The staggered sets of `fill` (preprocessor/staggered_fill.hpp) as particles of density rho:
/// the velocity particles first, at velocity v, then the stress particles (stress_point = 1, at
/// rest: stress-point sets their velocity from the nodes'), ids 0..N-1; h is left to the model.
template <int Dim>
Particles<Dim> staggered_particles(const StaggeredFill<Dim>& fill, double rho,
                                   const Vec<Dim>& v = Vec<Dim>::Zero()) {
  Particles<Dim> p;
  const std::size_t nodes = fill.velocity_x.size();
  p.resize(nodes + fill.stress_x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool stress = i >= nodes;
    p.x[i] = stress ? fill.stress_x[i - nodes] : fill.velocity_x[i];
    p.v[i] = stress ? Vec<Dim>::Zero() : v;
    p.m[i] = rho * (stress ? fill.stress_volume : fill.velocity_volume[i]);
    p.rho[i] = rho;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

/// Moves every particle by a uniform random offset in [-amplitude, amplitude]^Dim and scales
/// each h by a random factor in [1 - h_spread, 1 + h_spread].
template <int Dim>
void jitter(Particles<Dim>& p, double amplitude, double h_spread, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < Dim; ++d)
      p.x[i][d] += amplitude * u(random);
    p.h[i] *= 1.0 + h_spread * u(random);
  }
}

}  // namespace shard::testing
