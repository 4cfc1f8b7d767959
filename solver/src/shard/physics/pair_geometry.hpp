#pragma once
// What every pair term of particle i and neighbour j starts from: x_ij = x_i - x_j, r_ij^2, r_ij
// and the symmetric smoothing length h_ij = (h_i + h_j) / 2 (symmetric so that the pair forces are
// antisymmetric), and Monaghan's Pi_ij for the pair means of c and rho.

#include <cmath>
#include <cstddef>

#include "shard/particles/particles.hpp"
#include "shard/physics/monaghan_viscosity.hpp"

namespace shard {

template <int Dim>
struct PairGeometry {
  Vec<Dim> x_ij;
  double r2;
  double r;
  double h_ij;
};

template <int Dim>
inline PairGeometry<Dim> pair_geometry(const Particles<Dim>& p, std::size_t i, std::size_t j) {
  PairGeometry<Dim> g;
  g.x_ij = p.x[i] - p.x[j];
  g.r2 = g.x_ij.squaredNorm();
  g.r = std::sqrt(g.r2);
  g.h_ij = 0.5 * (p.h[i] + p.h[j]);
  return g;
}

/// Pi_ij of MonaghanViscosity for the pair, with c_ij and rho_ij the pair means.
template <int Dim>
inline double monaghan_pi(const MonaghanViscosity& av, const Particles<Dim>& p, std::size_t i,
                          std::size_t j, const PairGeometry<Dim>& g, const Vec<Dim>& v_ij) {
  return av.pi(v_ij.dot(g.x_ij), g.r2, g.h_ij, 0.5 * (p.c[i] + p.c[j]),
               0.5 * (p.rho[i] + p.rho[j]));
}

}  // namespace shard
