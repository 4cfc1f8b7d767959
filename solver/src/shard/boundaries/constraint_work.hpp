#pragma once
// The work the kinematic constraints (rigid walls, rigid surfaces, prescribed velocities:
// boundaries/boundary_conditions.hpp) do on the particles, so that the energy balance can credit
// it: a block that friction on a rigid plane brings to rest, or a body driven at a prescribed
// velocity, conserves E - W_b, not E (docs/solver.md, "Guards").
//
// A constraint changes a particle's velocity from v to v' by the impulse J = m (v' - v). The
// leapfrog moves the particle with the velocity after it, x_{n+1} = x_n + dt v_{n+1/2}, so the
// impulse's work on that path is
//   W = J . v',
// the discrete counterpart of F . dx (a force F in both half kicks changes the kinetic energy by
// dt (F_n + F_{n+1})/2 . v_{n+1/2}, plus dt^2 (|F_{n+1}|^2 - |F_n|^2)/8, which telescopes over
// the steps; Hairer, Lubich & Wanner, "Geometric numerical integration", 2006, ch. I.1.4).
// The rest of the kinetic energy the jump changes, -|J|^2 / (2 m), is not work: for a particle
// held on a wall it returns what the half kick before gave it (the particle does not move, and
// the held particle's kinetic energy at the full steps stays zero), and for a particle arriving
// at a wall it is the energy of the inelastic stop (-m u_n^2 / 2 for an approach speed u_n),
// which the balance keeps as the physical loss it is. The end-of-step constraint is credited
// with the velocity it leaves at the step's end; the drift that follows uses that velocity and
// one half kick more, a difference of second order.

#include <cstddef>
#include <cstdint>
#include <span>

#include "shard/core/parallel.hpp"
#include "shard/core/tensor_types.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

/// sum_i m_i (after_i - before_i) . after_i (J) over the points with mass m_i, leaving out those
/// whose `skip` entry is not zero (when `skip` is given).
template <int Dim>
double constraint_work(std::span<const double> m, std::span<const Vec<Dim>> before,
                       std::span<const Vec<Dim>> after, std::span<const std::int32_t> skip = {}) {
  double work = 0.0;
  const std::size_t n = m.size();
#pragma omp parallel for reduction(+ : work) schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    if (!skip.empty() && skip[i] != 0) continue;
    work += m[i] * (after[i] - before[i]).dot(after[i]);
  }
  return work;
}

/// sum_i m_i (after_i - before_i) (N s), the impulse J the constraints gave the points with mass
/// m_i, leaving out those whose `skip` entry is not zero (when `skip` is given): what the bodies'
/// momentum change owes to the walls and prescribed velocities (the run summary's momentum
/// balance, docs/results.md).
template <int Dim>
Vec<Dim> constraint_impulse(std::span<const double> m, std::span<const Vec<Dim>> before,
                            std::span<const Vec<Dim>> after,
                            std::span<const std::int32_t> skip = {}) {
  double jx = 0.0, jy = 0.0, jz = 0.0;
  const std::size_t n = m.size();
#pragma omp parallel for reduction(+ : jx, jy, jz) schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    if (!skip.empty() && skip[i] != 0) continue;
    const Vec<Dim> j = m[i] * (after[i] - before[i]);
    jx += j[0];
    if constexpr (Dim > 1) jy += j[1];
    if constexpr (Dim > 2) jz += j[2];
  }
  Vec<Dim> impulse;
  impulse[0] = jx;
  if constexpr (Dim > 1) impulse[1] = jy;
  if constexpr (Dim > 2) impulse[2] = jz;
  return impulse;
}

/// The work over the particles of p that carry momentum (a stress particle moves with its
/// velocity particles and carries none: simulation/diagnostics.hpp).
template <int Dim>
double constraint_work(const Particles<Dim>& p, std::span<const Vec<Dim>> before,
                       std::span<const Vec<Dim>> after) {
  return constraint_work<Dim>(p.m, before, after, p.stress_point);
}

/// The impulse over the particles of p that carry momentum.
template <int Dim>
Vec<Dim> constraint_impulse(const Particles<Dim>& p, std::span<const Vec<Dim>> before,
                            std::span<const Vec<Dim>> after) {
  return constraint_impulse<Dim>(p.m, before, after, p.stress_point);
}

}  // namespace shard
