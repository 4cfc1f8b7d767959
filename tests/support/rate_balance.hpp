#pragma once
// For tests of a formulation's rates: a small 2D cluster with random velocities, pressure and
// deviatoric stress, and the global balances its rates must satisfy (net force, net torque,
// net power of forces plus internal-energy change, each against a common scale).

#include <cmath>
#include <random>

#include "support/lattice.hpp"

namespace shard::testing {

/// An n x n jittered 2D lattice cluster with |v| ~ 10 m/s, pressure pressure_scale
/// (1 +- 0.5), c = 300 m/s, and a deviatoric stress of scale shear_scale.
inline Particles<2> stressed_cluster(int n, double jitter_h, unsigned seed, double pressure_scale,
                                     double shear_scale) {
  auto p = lattice_particles<2>(n, 0.01, 1.3);
  jitter(p, 0.002, jitter_h, seed);
  std::mt19937_64 random(seed + 1000);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i] = Vec<2>(10 * u(random), 10 * u(random));
    p.p[i] = pressure_scale * (1.0 + 0.5 * u(random));
    p.c[i] = 300.0;
    p.S[i] << shear_scale * u(random), 0.3 * shear_scale, 0.3 * shear_scale,
        -shear_scale * u(random);
  }
  return p;
}

struct RateBalance {
  Vec<2> force = Vec<2>::Zero();  ///< sum m a
  double torque = 0.0;            ///< sum m x (x) a, z component
  double power = 0.0;             ///< sum m (v . a + de/dt)
  double scale = 0.0;             ///< sum m |a| (1 + |v|): the round-off scale of the three
};

inline RateBalance rate_balance(const Particles<2>& p) {
  RateBalance b;
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.force += p.m[i] * p.a[i];
    b.torque += p.m[i] * (p.x[i][0] * p.a[i][1] - p.x[i][1] * p.a[i][0]);
    b.power += p.m[i] * (p.v[i].dot(p.a[i]) + p.de[i]);
    b.scale += p.m[i] * p.a[i].norm() * (1.0 + p.v[i].norm());
  }
  return b;
}

}  // namespace shard::testing
