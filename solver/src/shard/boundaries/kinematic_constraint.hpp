#pragma once
// The kinematic (velocity-level) non-penetration constraint of a rigid wall on one particle, as
// the rigid walls of explicit codes impose it (Hallquist, LS-DYNA Theory Manual, "Rigid walls"),
// with Coulomb friction. Shared by rigid planes (rigid_plane.hpp) and rigid triangulated surfaces
// (rigid_surface.hpp): they differ only in where the particle's local plane is.
//
// The local plane passes through x_c with unit normal n (towards the particle's side) and moves
// with the wall's velocity v_w. The particle's gap is
//   g_i = (x_i - x_c) . n - s,
// s being the offset (the distance of a touching particle's centre from the wall), and its
// relative velocity u = v_i - v_w has the normal part u_n = u . n. A rule gives the least u_n
// allowed (kFree: no constraint):
//   - before the drift from t to t + dt (DriftRule): a drift that would end past the plane,
//     g_i + dt u_n < 0, ends on it: u_n >= -g_i / dt. A particle already past it (g_i < 0: it
//     started closer to the wall than a touching particle, as the centroids of a mesh fill's
//     cells next to the wall do) may not go deeper, u_n >= 0, but is not pushed out: raising
//     u_n to -g_i / dt would throw it off the wall at a speed of order (offset / dt), far above
//     any physical speed, and inject that kinetic energy into the body (a 0.8 mm mesh-filled
//     Taylor bar gained 29 % of its energy, 290 % at a third of the step);
//   - between drifts (ContactRule): a touching particle, g_i <= kTouchingFraction h_i, may not
//     approach: u_n >= 0.
// Where u_n is below that least value u_n' it is raised to it, and the tangential relative
// velocity u_t is reduced by mu (u_n' - u_n), never reversed: a Coulomb impulse,
// |dp_t| <= mu |dp_n| (LS-DYNA Theory Manual, "Rigid walls": the tangential force is limited by
// the friction coefficient times the normal force). The impulse m_i (u' - u) is the wall's on the
// particle.

#include <algorithm>
#include <cstddef>
#include <limits>

#include "shard/core/parallel.hpp"
#include "shard/core/tensor_types.hpp"

namespace shard::kinematic_constraint {

/// The "no constraint" least normal velocity.
inline constexpr double kFree = -std::numeric_limits<double>::infinity();

/// Touching tolerance, relative to the particle's smoothing length: round-off of the drift to the
/// wall.
inline constexpr double kTouchingFraction = 1e-9;

/// Before the drift from t to t + dt: a drift that would cross the plane ends on it,
/// u_n >= -g / dt; a particle already past the plane may not go deeper, u_n >= 0.
struct DriftRule {
  double dt = 0.0;  ///< s
  double operator()(double gap, double u_n, double /*h*/) const {
    if (gap + dt * u_n >= 0.0) return kFree;
    return gap >= 0.0 ? -gap / dt : 0.0;
  }
};

/// After a kick or the prediction: a touching particle (g <= kTouchingFraction h) may not approach
/// the plane, u_n >= 0.
struct ContactRule {
  double operator()(double gap, double /*u_n*/, double h) const {
    return gap > kTouchingFraction * h ? kFree : 0.0;
  }
};

/// Relative velocity u with its normal part raised to at least u_n_min, and its tangential part
/// reduced by mu times the normal change (never reversed).
template <int Dim>
Vec<Dim> with_normal_velocity_at_least(const Vec<Dim>& u, const Vec<Dim>& n, double u_n_min,
                                       double mu) {
  const double u_n = u.dot(n);
  if (u_n >= u_n_min) return u;
  const double du_n = u_n_min - u_n;
  Vec<Dim> u_t = u - u_n * n;
  const double speed_t = u_t.norm();
  if (speed_t > 0.0) u_t *= std::max(0.0, speed_t - mu * du_n) / speed_t;
  return u_t + u_n_min * n;
}

/// A rigid wall's local plane as one particle sees it.
template <int Dim>
struct LocalPlane {
  Vec<Dim> point;     ///< m, x_c: a point of the plane now
  Vec<Dim> normal;    ///< unit normal n, towards the particle
  Vec<Dim> velocity;  ///< m/s, v_w: the wall's velocity
  double offset;      ///< m, s
  double friction;    ///< Coulomb mu
};

/// Constrains the velocity v of the particle at x (mass m, smoothing length h) against the local
/// plane as rule says; returns the impulse m (v' - v) the wall gives it (N s).
template <int Dim, class Rule>
Vec<Dim> constrain_particle(const LocalPlane<Dim>& plane, const Vec<Dim>& x, double m, double h,
                            Vec<Dim>& v, const Rule& rule) {
  const double gap = (x - plane.point).dot(plane.normal) - plane.offset;
  const Vec<Dim> u = v - plane.velocity;
  const double u_min = rule(gap, u.dot(plane.normal), h);
  if (u_min == kFree) return Vec<Dim>::Zero();
  const Vec<Dim> constrained =
      with_normal_velocity_at_least<Dim>(u, plane.normal, u_min, plane.friction);
  v = constrained + plane.velocity;
  return m * (constrained - u);
}

/// Sums impulse(i) over i = 0 .. n - 1 in an OpenMP loop over particles (static schedule, one
/// partial sum per thread, no atomics); impulse(i) constrains particle i and returns its impulse.
template <int Dim, class Impulse>
Vec<Dim> sum_over_particles(std::size_t n, const Impulse& impulse) {
  Vec<Dim> total = Vec<Dim>::Zero();
#pragma omp parallel if (parallel_worth(n))
  {
    Vec<Dim> mine = Vec<Dim>::Zero();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      mine += impulse(i);
#pragma omp critical
    total += mine;
  }
  return total;
}

}  // namespace shard::kinematic_constraint
