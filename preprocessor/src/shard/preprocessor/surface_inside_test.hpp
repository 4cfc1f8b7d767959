#pragma once
// Which points lie inside a closed triangulated surface: CGAL's Side_of_triangle_mesh (ray
// shooting against an AABB tree of the triangles, CGAL 5.5 manual, Polygon Mesh Processing,
// section "Inside test"). One of the two translation units that include CGAL; the CGAL types stay
// behind a pointer so that this header is light.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

class SurfaceInsideTest {
 public:
  /// Builds the search tree. Throws std::invalid_argument when the triangles do not form a
  /// surface CGAL can hold (e.g. an edge shared by more than two triangles).
  explicit SurfaceInsideTest(const TriangleSurface& surface);
  ~SurfaceInsideTest();
  SurfaceInsideTest(const SurfaceInsideTest&) = delete;
  SurfaceInsideTest& operator=(const SurfaceInsideTest&) = delete;

  /// 1 for each point strictly inside or on the surface, 0 outside; threaded with OpenMP.
  std::vector<std::uint8_t> classify(std::span<const Vec<3>> points) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shard
