#pragma once
// The signed distance to a closed triangulated surface (signed_distance.hpp): the distance to the
// closest point of its triangles from CGAL's AABB tree (CGAL 5.5 manual, 3D Fast Intersection and
// Distance Computation), the sign from CGAL's inside test (Side_of_triangle_mesh, as
// surface_inside_test.hpp). A CGAL translation unit: the CGAL types stay behind a pointer.

#include <memory>

#include "shard/preprocessor/signed_distance.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

class SurfaceDistance final : public SignedDistance {
 public:
  /// Builds the search trees. Throws std::invalid_argument when the triangles do not form a
  /// surface CGAL can hold (e.g. an edge shared by more than two triangles).
  explicit SurfaceDistance(const TriangleSurface& surface);
  ~SurfaceDistance() override;
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  /// The normal is the direction from the closest point to x (away from the body), or the
  /// closest triangle's normal for a point on the surface.
  double operator()(const Vec<3>& x, Vec<3>& normal) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shard
