#include "shard/boundaries/rigid_surface.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "shard/boundaries/closest_point.hpp"
#include "shard/boundaries/kinematic_constraint.hpp"

namespace shard {

namespace {

/// Cells of the bucket grid: at most this many per facet (and a floor for tiny surfaces), so that
/// its memory stays proportional to the surface's.
constexpr std::size_t kCellsPerFacet = 8;
constexpr std::size_t kMinimumCells = 4096;

const char* facet_word(int dim) {
  return dim == 3 ? "triangle" : dim == 2 ? "segment" : "point";
}

/// "(x, y, z)" for messages.
template <int Dim>
std::string format_point(const Vec<Dim>& x) {
  std::ostringstream text;
  text << "(";
  for (int d = 0; d < Dim; ++d)
    text << (d == 0 ? "" : ", ") << x[d];
  text << ")";
  return text.str();
}

template <int Dim>
double squared_distance_to_box(const Vec<Dim>& y, const typename FacetGrid<Dim>::Box& box) {
  const Vec<Dim> outside = (box[0] - y).cwiseMax(y - box[1]).cwiseMax(0.0);
  return outside.squaredNorm();
}

}  // namespace

template <int Dim>
RigidSurface<Dim>::RigidSurface(std::vector<Vec<Dim>> vertices, std::vector<Facet> facets,
                                double search_distance)
    : vertices_(std::move(vertices)), facets_(std::move(facets)) {
  if (facets_.empty()) throw std::invalid_argument("rigid surface: it has no facets");
  if (!(search_distance > 0.0) || !std::isfinite(search_distance))
    throw std::invalid_argument("rigid surface: search distance must be > 0 (got " +
                                std::to_string(search_distance) + ")");
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (!vertices_[v].allFinite())
      throw std::invalid_argument("rigid surface: vertex " + std::to_string(v) +
                                  " has a coordinate that is not finite");
  }
  corners_.reserve(facets_.size());
  boxes_.reserve(facets_.size());
  for (std::size_t k = 0; k < facets_.size(); ++k) {
    Corners corners;
    for (int j = 0; j < Dim; ++j) {
      const int v = facets_[k][j];
      if (v < 0 || static_cast<std::size_t>(v) >= vertices_.size())
        throw std::invalid_argument("rigid surface: " + std::string(facet_word(Dim)) + " " +
                                    std::to_string(k) + " names vertex " + std::to_string(v) +
                                    ", but there are " + std::to_string(vertices_.size()));
      corners[j] = vertices_[static_cast<std::size_t>(v)];
    }
    if (facet_is_degenerate<Dim>(corners)) {
      std::ostringstream message;
      message << "rigid surface: " << facet_word(Dim) << " " << k
              << (Dim == 2 ? " has no length" : " has no area") << " (corners";
      for (int j = 0; j < Dim; ++j)
        message << (j == 0 ? " " : ", ") << format_point<Dim>(corners[j]);
      message << (Dim == 2 ? ": they coincide)" : ": they coincide or are collinear)");
      throw std::invalid_argument(message.str());
    }
    typename FacetGrid<Dim>::Box box{corners[0], corners[0]};
    for (const Vec<Dim>& corner : corners) {
      box[0] = box[0].cwiseMin(corner);
      box[1] = box[1].cwiseMax(corner);
    }
    corners_.push_back(corners);
    boxes_.push_back(box);
  }
  grid_ = FacetGrid<Dim>(boxes_, search_distance,
                         std::max(kMinimumCells, kCellsPerFacet * facets_.size()));
}

template <int Dim>
void RigidSurface<Dim>::validate() const {
  if (!(friction >= 0.0)) throw std::invalid_argument("rigid surface: friction must be >= 0");
  if (!(offset >= 0.0)) throw std::invalid_argument("rigid surface: offset must be >= 0");
}

template <int Dim>
bool RigidSurface<Dim>::acts_on(int body) const {
  return bodies.empty() || std::find(bodies.begin(), bodies.end(), body) != bodies.end();
}

template <int Dim>
std::optional<typename RigidSurface<Dim>::Nearest> RigidSurface<Dim>::nearest(const Vec<Dim>& y,
                                                                              double r) const {
  std::optional<Nearest> best;
  double best_squared = r * r;
  grid_.for_each_near(y, r, [&](std::size_t k) {
    if (squared_distance_to_box<Dim>(y, boxes_[k]) > best_squared) return;
    const Vec<Dim> c = closest_point_on_facet<Dim>(y, corners_[k]);
    const double squared = (y - c).squaredNorm();
    if (squared > best_squared || (best && squared == best_squared)) return;
    best_squared = squared;
    best = Nearest{c, std::sqrt(squared), k};
  });
  return best;
}

template <int Dim>
std::optional<double> surface_gap(const RigidSurface<Dim>& surface, const Particles<Dim>& p,
                                  std::size_t i, double t, double r) {
  const auto nearest = surface.nearest(p.x[i] - t * surface.velocity, r);
  if (!nearest) return std::nullopt;
  return nearest->distance - surface.offset;
}

template <int Dim>
void check_no_particle_on_surface(const RigidSurface<Dim>& surface, std::size_t index,
                                  const Particles<Dim>& p, double t) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!surface.acts_on(p.body[i])) continue;
    const auto nearest = surface.nearest(p.x[i] - t * surface.velocity,
                                         kinematic_constraint::kTouchingFraction * p.h[i]);
    if (!nearest) continue;
    std::ostringstream message;
    message << "particle id " << p.id[i] << " lies on rigid surface " << index << " (distance "
            << nearest->distance << " m at " << format_point<Dim>(p.x[i])
            << "): the side it is on is undefined, so the surface cannot hold it; move its body off"
            << " the surface by at least the surface's offset (" << surface.offset << " m)";
    throw std::invalid_argument(message.str());
  }
}

namespace {

/// Further passes of the drift constraint at a concave edge or corner (see constrain_drift).
constexpr int kCornerPasses = 3;

/// Directions from the nearest point within this of the facet's normal (1 - cosine) are the
/// normal's: an angle of 4.5e-5 rad.
constexpr double kFaceNormalTolerance = 1e-9;

/// The local plane through the surface point c (surface frame) as the particle at y (surface
/// frame) sees it: normal from c to y, or the facet's own normal where y is on the surface.
/// Where the direction from c is the facet's normal (y above the face, or above an edge between
/// coplanar facets), to within kFaceNormalTolerance, the facet's own normal on y's side is taken:
/// the direction carries the round-off of c over the distance |y - c|, which with a small offset
/// (stress-point's 1e-3 dx) tilts it by 1e-13 and more (two triangles then held a bar's node on
/// their shared edge measurably differently from a plane).
template <int Dim>
kinematic_constraint::LocalPlane<Dim> local_plane(const RigidSurface<Dim>& surface,
                                                  const Vec<Dim>& y, const Vec<Dim>& c,
                                                  std::size_t facet, const Vec<Dim>& shift) {
  const double d = (y - c).norm();
  const Vec<Dim> n_facet = facet_normal<Dim>(surface.corners(facet));
  Vec<Dim> n = n_facet;
  if (d > 0.0) {
    n = (y - c) / d;
    const double cosine = n.dot(n_facet);
    if (std::abs(cosine) > 1.0 - kFaceNormalTolerance)
      n = cosine > 0.0 ? n_facet : Vec<Dim>(-n_facet);
  }
  return {c + shift, n, surface.velocity, surface.offset, surface.friction};
}

}  // namespace

template <int Dim>
Vec<Dim> constrain_drift(const RigidSurface<Dim>& surface, const Particles<Dim>& p,
                         std::span<Vec<Dim>> v_half, double t, double dt) {
  using namespace kinematic_constraint;
  const Vec<Dim> shift = t * surface.velocity;  // the surface's frame to the world's
  const DriftRule rule{dt};
  return sum_over_particles<Dim>(p.size(), [&](std::size_t i) -> Vec<Dim> {
    // A stress particle (stress-point) moves with its velocity particles: see rigid_surface.hpp.
    if (!surface.acts_on(p.body[i]) || p.stress_point[i] != 0) return Vec<Dim>::Zero();
    const Vec<Dim> y = p.x[i] - shift;
    const double tolerance = kTouchingFraction * p.h[i];
    // A particle farther than s + dt |u| cannot reach the surface in the drift.
    const double reach = surface.offset + dt * (v_half[i] - surface.velocity).norm() + tolerance;
    const auto nearest = surface.nearest(y, reach);
    if (!nearest) return Vec<Dim>::Zero();
    Vec<Dim> impulse =
        constrain_particle<Dim>(local_plane(surface, y, nearest->point, nearest->facet, shift),
                                p.x[i], p.m[i], p.h[i], v_half[i], rule);
    // At a concave edge or corner the drift held off the nearest facet can still end closer than
    // s to another one, k: then it is held off k as well, by the local plane at k's point c_k
    // nearest to the particle now. Since c_k is the nearest point of the convex facet k,
    // (q - c_k) . n_k <= 0 for every point q of k, so a drift that ends at (y_end - c_k) . n_k >= s
    // ends at least s from all of k. A few passes, for corners sharper than a right angle. Where
    // the surface is flat or convex about the nearest point, the drift already ends at least s
    // from every point of it and nothing more is done.
    for (int pass = 0; pass < kCornerPasses; ++pass) {
      const Vec<Dim> y_end = y + dt * (v_half[i] - surface.velocity);
      const auto end = surface.nearest(y_end, surface.offset);
      if (!end || end->distance >= surface.offset - tolerance) break;
      const Vec<Dim> c = closest_point_on_facet<Dim>(y, surface.corners(end->facet));
      impulse += constrain_particle<Dim>(local_plane(surface, y, c, end->facet, shift), p.x[i],
                                         p.m[i], p.h[i], v_half[i], rule);
    }
    return impulse;
  });
}

template <int Dim>
Vec<Dim> constrain_contact_velocity(const RigidSurface<Dim>& surface, Particles<Dim>& p, double t) {
  using namespace kinematic_constraint;
  const Vec<Dim> shift = t * surface.velocity;
  const ContactRule rule;
  return sum_over_particles<Dim>(p.size(), [&](std::size_t i) -> Vec<Dim> {
    if (!surface.acts_on(p.body[i]) || p.stress_point[i] != 0) return Vec<Dim>::Zero();
    const Vec<Dim> y = p.x[i] - shift;
    const double touching = surface.offset + kTouchingFraction * p.h[i];
    // Every facet the particle touches (two or more in a concave corner) holds it: the local
    // plane at each one's nearest point. Facets sharing that point give the same plane, which
    // acts once.
    Vec<Dim> impulse = Vec<Dim>::Zero();
    surface.grid().for_each_near(y, touching, [&](std::size_t k) {
      const Vec<Dim> c = closest_point_on_facet<Dim>(y, surface.corners(k));
      if ((y - c).norm() > touching) return;
      impulse += constrain_particle<Dim>(local_plane(surface, y, c, k, shift), p.x[i], p.m[i],
                                         p.h[i], p.v[i], rule);
    });
    return impulse;
  });
}

template class RigidSurface<1>;
template void check_no_particle_on_surface(const RigidSurface<1>&, std::size_t, const Particles<1>&,
                                           double);
template class RigidSurface<2>;
template void check_no_particle_on_surface(const RigidSurface<2>&, std::size_t, const Particles<2>&,
                                           double);
template class RigidSurface<3>;
template void check_no_particle_on_surface(const RigidSurface<3>&, std::size_t, const Particles<3>&,
                                           double);
template std::optional<double> surface_gap(const RigidSurface<1>&, const Particles<1>&, std::size_t,
                                           double, double);
template std::optional<double> surface_gap(const RigidSurface<2>&, const Particles<2>&, std::size_t,
                                           double, double);
template std::optional<double> surface_gap(const RigidSurface<3>&, const Particles<3>&, std::size_t,
                                           double, double);
template Vec<1> constrain_drift(const RigidSurface<1>&, const Particles<1>&, std::span<Vec<1>>,
                                double, double);
template Vec<2> constrain_drift(const RigidSurface<2>&, const Particles<2>&, std::span<Vec<2>>,
                                double, double);
template Vec<3> constrain_drift(const RigidSurface<3>&, const Particles<3>&, std::span<Vec<3>>,
                                double, double);
template Vec<1> constrain_contact_velocity(const RigidSurface<1>&, Particles<1>&, double);
template Vec<2> constrain_contact_velocity(const RigidSurface<2>&, Particles<2>&, double);
template Vec<3> constrain_contact_velocity(const RigidSurface<3>&, Particles<3>&, double);

}  // namespace shard
