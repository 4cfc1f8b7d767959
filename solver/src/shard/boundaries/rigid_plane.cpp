#include "shard/boundaries/rigid_plane.hpp"

#include <algorithm>
#include <stdexcept>

#include "shard/boundaries/kinematic_constraint.hpp"

namespace shard {

template <int Dim>
void RigidPlane<Dim>::validate() const {
  if (!(normal.norm() > 0.0)) throw std::invalid_argument("rigid plane: normal must not be zero");
  if (!(friction >= 0.0)) throw std::invalid_argument("rigid plane: friction must be >= 0");
  if (!(offset >= 0.0)) throw std::invalid_argument("rigid plane: offset must be >= 0");
}

template <int Dim>
bool RigidPlane<Dim>::acts_on(int body) const {
  return bodies.empty() || std::find(bodies.begin(), bodies.end(), body) != bodies.end();
}

template <int Dim>
double plane_gap(const RigidPlane<Dim>& plane, const Particles<Dim>& p, std::size_t i, double t) {
  const Vec<Dim> n = plane.normal.normalized();
  return (p.x[i] - plane.point - t * plane.velocity).dot(n) - plane.offset;
}

namespace {

/// Applies rule to every particle the plane acts on, the plane's local plane being the plane
/// itself; returns the impulse the plane gives.
template <int Dim, class Rule>
Vec<Dim> constrain_against(const RigidPlane<Dim>& plane, const Particles<Dim>& p,
                           std::span<Vec<Dim>> v, double t, const Rule& rule) {
  const kinematic_constraint::LocalPlane<Dim> local{plane.point + t * plane.velocity,
                                                    plane.normal.normalized(), plane.velocity,
                                                    plane.offset, plane.friction};
  return kinematic_constraint::sum_over_particles<Dim>(p.size(), [&](std::size_t i) -> Vec<Dim> {
    // A stress particle (stress-point) carries no momentum of its own: it moves with the
    // velocity particles the plane holds (VelocityFollowers::follow_velocities), so it is left
    // alone.
    if (!plane.acts_on(p.body[i]) || p.stress_point[i] != 0) return Vec<Dim>::Zero();
    return kinematic_constraint::constrain_particle<Dim>(local, p.x[i], p.m[i], p.h[i], v[i], rule);
  });
}

}  // namespace

template <int Dim>
Vec<Dim> constrain_drift(const RigidPlane<Dim>& plane, const Particles<Dim>& p,
                         std::span<Vec<Dim>> v_half, double t, double dt) {
  return constrain_against(plane, p, v_half, t, kinematic_constraint::DriftRule{dt});
}

template <int Dim>
Vec<Dim> constrain_contact_velocity(const RigidPlane<Dim>& plane, Particles<Dim>& p, double t) {
  return constrain_against(plane, p, std::span<Vec<Dim>>(p.v), t,
                           kinematic_constraint::ContactRule{});
}

template struct RigidPlane<1>;
template double plane_gap(const RigidPlane<1>&, const Particles<1>&, std::size_t, double);
template Vec<1> constrain_drift(const RigidPlane<1>&, const Particles<1>&, std::span<Vec<1>>,
                                double, double);
template Vec<1> constrain_contact_velocity(const RigidPlane<1>&, Particles<1>&, double);
template struct RigidPlane<2>;
template double plane_gap(const RigidPlane<2>&, const Particles<2>&, std::size_t, double);
template Vec<2> constrain_drift(const RigidPlane<2>&, const Particles<2>&, std::span<Vec<2>>,
                                double, double);
template Vec<2> constrain_contact_velocity(const RigidPlane<2>&, Particles<2>&, double);
template struct RigidPlane<3>;
template double plane_gap(const RigidPlane<3>&, const Particles<3>&, std::size_t, double);
template Vec<3> constrain_drift(const RigidPlane<3>&, const Particles<3>&, std::span<Vec<3>>,
                                double, double);
template Vec<3> constrain_contact_velocity(const RigidPlane<3>&, Particles<3>&, double);

}  // namespace shard
