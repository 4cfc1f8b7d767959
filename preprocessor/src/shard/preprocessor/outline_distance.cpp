#include "shard/preprocessor/outline_distance.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "shard/preprocessor/cgal_surface_mesh.hpp"

namespace shard {

namespace {
using cgal::Kernel;
using cgal::Point;
using Segment = Kernel::Segment_3;
using Primitive = CGAL::AABB_segment_primitive<Kernel, std::vector<Segment>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

/// An edge a -> b of the outline (the body on its left), with its outward unit normal and the
/// pseudonormals at its ends (its normal plus that of the edge before, resp. after it).
struct Edge {
  Vec<2> a, b;
  Vec<2> normal;
  Vec<2> at_a, at_b;
};
}  // namespace

struct OutlineDistance::Impl {
  std::vector<Edge> edges;
  std::vector<Segment> segments;  ///< the edges in z = 0, by the same index
  std::unique_ptr<Tree> tree;
};

OutlineDistance::OutlineDistance(const PlanarOutline& outline) : impl_(std::make_unique<Impl>()) {
  std::vector<Edge>& edges = impl_->edges;
  for (const std::vector<Vec<2>>& loop : outline.loops) {
    const std::size_t n = loop.size(), first = edges.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec<2>& a = loop[k];
      const Vec<2>& b = loop[(k + 1) % n];
      const Vec<2> d = b - a;
      if (!(d.norm() > 0.0))
        throw std::invalid_argument("outline distance: an edge of the outline has no length");
      // The body on the left of a -> b: the outward normal is d turned clockwise.
      edges.push_back({a, b, Vec<2>(d[1], -d[0]) / d.norm(), Vec<2>::Zero(), Vec<2>::Zero()});
    }
    for (std::size_t k = 0; k < n; ++k) {
      Edge& e = edges[first + k];
      e.at_a = e.normal + edges[first + (k + n - 1) % n].normal;
      e.at_b = e.normal + edges[first + (k + 1) % n].normal;
    }
  }
  if (edges.empty()) throw std::invalid_argument("outline distance: the outline has no edges");
  impl_->segments.reserve(edges.size());
  for (const Edge& e : edges)
    impl_->segments.emplace_back(Point(e.a[0], e.a[1], 0.0), Point(e.b[0], e.b[1], 0.0));
  impl_->tree = std::make_unique<Tree>(impl_->segments.cbegin(), impl_->segments.cend());
  impl_->tree->build();
  impl_->tree->accelerate_distance_queries();
}

OutlineDistance::~OutlineDistance() = default;

double OutlineDistance::operator()(const Vec<2>& x, Vec<2>& normal) const {
  const auto closest = impl_->tree->closest_point_and_primitive(Point(x[0], x[1], 0.0));
  const Edge& e = impl_->edges[static_cast<std::size_t>(closest.second - impl_->segments.cbegin())];
  // The closest point of the edge, and which pseudonormal holds there: the edge's inside it,
  // a vertex's at its ends.
  const Vec<2> d = e.b - e.a;
  const double t = std::clamp((x - e.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  const Vec<2> p = e.a + t * d;
  const Vec<2>& pseudonormal = t == 0.0 ? e.at_a : t == 1.0 ? e.at_b : e.normal;
  const Vec<2> r = x - p;
  const double distance = r.norm();
  const bool outside = r.dot(pseudonormal) > 0.0;
  if (distance > 1e-12 * (1.0 + p.norm()))
    normal = (outside ? 1.0 : -1.0) * r / distance;
  else
    normal = pseudonormal.norm() > 0.0 ? Vec<2>(pseudonormal.normalized()) : e.normal;
  return outside ? distance : -distance;
}

}  // namespace shard
