#pragma once
// A rigid surface that bodies hit: a wall, a die or a shaped target given as facets (triangles
// in 3D, segments in 2D; points in 1D), translating rigidly with a constant velocity v_w, with
// Coulomb friction. It imposes the kinematic (velocity-level) non-penetration constraint of the
// rigid walls of explicit codes (Hallquist, LS-DYNA Theory Manual, "Rigid walls"), exactly as a
// rigid plane does (rigid_plane.hpp, kinematic_constraint.hpp), against a local plane per particle:
//
//   - the surface's point nearest to the particle, c_i (the closest point on each facet after
//     Ericson, Real-Time Collision Detection, 2005, section 5.1.5; closest_point.hpp), queried in
//     the surface's own frame, y_i = x_i - v_w t, and moved back, x_c = c_i + v_w t;
//   - the unit normal n_i = (y_i - c_i) / |y_i - c_i|, from the nearest point to the particle.
//
// So the gap is g_i = |y_i - c_i| - s, the distance to the surface less the offset s (half the
// particle spacing, as for planes; for stress-point, whose velocity particles sit on the body's
// faces, a thousandth of it: boundary_builder.cpp). The normal is that of the facet's plane where
// the nearest point is inside a face, and turns around an edge or a corner where it is on one:
// convex edges and corners push particles off along the direction to them. The surface is
// two-sided: a particle is held off whichever side it is on, and an open surface (a sheet) works; a
// closed one need not be oriented. So a particle must not lie on the surface (|y_i - c_i| = 0, or
// round-off of it), where its side, and the normal, are undefined: the simulation refuses one that
// starts there (check_no_particle_on_surface), and an offset s > 0 keeps every held particle off
// it. If one gets there all the same, it takes the facet's own normal (closest_point.hpp
// facet_normal). A stress particle (stress-point) is left alone: it carries no momentum of
// its own and moves with the velocity particles the surface holds
// (VelocityFollowers::follow_velocities).
//
// Concave edges and corners (the inside of a die): a drift held off the nearest facet can end
// closer than s to another facet k; it is then also held off the local plane at k's point nearest
// to the particle (c_k, normal from c_k to y_i), a few passes at most. As c_k is the nearest point
// of the convex facet k, every point q of k has (q - c_k) . n_k <= 0, so the drift then ends at
// least s from all of k. Between drifts every facet a particle touches holds it (u_n >= 0 against
// each). Where the surface is flat or convex about the nearest point the drift ends at least s
// from all of it, so these passes change nothing there (a flat surface of many facets acts as one
// plane, to round-off).
//
// Only particles whose constraint may act query the surface: those within s + dt |u_i| of it
// before a drift (u_i = v_i - v_w: no farther particle can reach the surface in the step) and
// within s (plus the touching tolerance) between drifts. A uniform bucket grid over the facets
// (facet_grid.hpp), built once in the surface's own frame, finds the facets near y_i; a facet's
// bounding box is checked before its closest point is computed. The impulses the surface gives
// are summed as its force on the bodies. As for planes, the SPH sums are not mirrored across it.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "shard/boundaries/facet_grid.hpp"
#include "shard/core/tensor_types.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class RigidSurface {
 public:
  /// A facet's corners, as vertex indices: a triangle (3D), a segment (2D), a point (1D).
  using Facet = std::array<int, Dim>;
  /// A facet's corners as coordinates.
  using Corners = std::array<Vec<Dim>, Dim>;

  Vec<Dim> velocity = Vec<Dim>::Zero();  ///< m/s, the surface's rigid translation
  double friction = 0.0;                 ///< Coulomb coefficient mu, >= 0
  double offset = 0.0;                   ///< m, s: centre-to-surface distance at contact, >= 0
  std::vector<int> bodies;               ///< the bodies it acts on; empty: all

  /// The surface of the facets over the vertices (m, at t = 0). search_distance (m, > 0) sizes the
  /// bucket grid (its cells and reach): about the distance within which particles are constrained,
  /// the offset plus a few particle spacings; it sets the speed of the queries, never their result.
  /// Throws std::invalid_argument for no facets, a vertex index out of range, a vertex that is not
  /// finite, a degenerate facet (closest_point.hpp facet_is_degenerate: "facet 3 has no area") or a
  /// search_distance that is not > 0.
  RigidSurface(std::vector<Vec<Dim>> vertices, std::vector<Facet> facets, double search_distance);

  const std::vector<Vec<Dim>>& vertices() const { return vertices_; }
  const std::vector<Facet>& facets() const { return facets_; }
  /// Facet k's corners (m, at t = 0).
  const Corners& corners(std::size_t k) const { return corners_[k]; }
  const FacetGrid<Dim>& grid() const { return grid_; }

  /// Throws std::invalid_argument for a negative friction coefficient or offset.
  void validate() const;
  /// Whether the surface acts on particles of body.
  bool acts_on(int body) const;

  /// The surface's nearest point to y within distance r, in the surface's own frame (where it is
  /// at t = 0); none when no point of it is that close.
  struct Nearest {
    Vec<Dim> point;   ///< m, the nearest point c
    double distance;  ///< m, |y - c|
    std::size_t facet;
  };
  std::optional<Nearest> nearest(const Vec<Dim>& y, double r) const;

 private:
  std::vector<Vec<Dim>> vertices_;
  std::vector<Facet> facets_;
  std::vector<Corners> corners_;                     ///< per facet, for the queries
  std::vector<typename FacetGrid<Dim>::Box> boxes_;  ///< per facet: bounding box
  FacetGrid<Dim> grid_;
};

/// The surface's gap to particle i at time t (m): its distance to the surface less the offset;
/// none when the particle is farther than r (m) from the surface.
template <int Dim>
std::optional<double> surface_gap(const RigidSurface<Dim>& surface, const Particles<Dim>& p,
                                  std::size_t i, double t, double r);

/// Throws std::invalid_argument, naming the particle id, the surface (`index`, its place among
/// the model's surfaces) and the distance, where a particle the surface acts on lies on it at time
/// t (within the touching tolerance): the side it is on, and so the way to hold it, is undefined.
template <int Dim>
void check_no_particle_on_surface(const RigidSurface<Dim>& surface, std::size_t index,
                                  const Particles<Dim>& p, double t);

/// Constrains the half-step velocities v_half of the particles the surface acts on, for the
/// drift from t to t + dt; returns the impulse (N s) the surface gives them.
template <int Dim>
Vec<Dim> constrain_drift(const RigidSurface<Dim>& surface, const Particles<Dim>& p,
                         std::span<Vec<Dim>> v_half, double t, double dt);

/// Removes the approaching normal relative velocity (with friction) of the particles touching the
/// surface at time t, in p.v; returns the impulse (N s) the surface gives them.
template <int Dim>
Vec<Dim> constrain_contact_velocity(const RigidSurface<Dim>& surface, Particles<Dim>& p, double t);

extern template class RigidSurface<1>;
extern template class RigidSurface<2>;
extern template class RigidSurface<3>;

}  // namespace shard
