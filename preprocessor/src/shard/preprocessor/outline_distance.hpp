#pragma once
// The signed distance to a planar shape's outline (signed_distance.hpp, 2D): the distance to the
// closest point of its edges, from CGAL's AABB tree over the edges as segments in the plane z = 0
// (CGAL 5.5 manual, 3D Fast Intersection and Distance Computation), and the sign from the
// outward pseudonormal at that point (Baerentzen & Aanaes 2005, "Signed distance computation using
// the angle weighted pseudonormal", IEEE Trans. Vis. Comput. Graph. 11, 243): the edge's normal
// for a point of an edge, the sum of the two edges' unit normals at a vertex (in 2D both angles
// are pi), outside where (x - closest) . pseudonormal > 0. Exact for the polygon. A CGAL
// translation unit: the CGAL types stay behind a pointer.

#include <memory>

#include "shard/preprocessor/planar_outline.hpp"
#include "shard/preprocessor/signed_distance.hpp"

namespace shard {

class OutlineDistance final : public PlanarSignedDistance {
 public:
  /// Builds the search tree over the outline's edges. Throws std::invalid_argument for an
  /// outline with no edges or an edge of no length.
  explicit OutlineDistance(const PlanarOutline& outline);
  ~OutlineDistance() override;
  OutlineDistance(const OutlineDistance&) = delete;
  OutlineDistance& operator=(const OutlineDistance&) = delete;

  /// The normal is the direction from the closest point to x (away from the body), or the
  /// pseudonormal there, normalised, for a point on the outline.
  double operator()(const Vec<2>& x, Vec<2>& normal) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shard
