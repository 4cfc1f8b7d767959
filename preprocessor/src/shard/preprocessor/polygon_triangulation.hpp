#pragma once
// The triangulation of one polygon of a mesh file (an OBJ, OFF or PLY face of more than three
// corners) by ear clipping (D. Eberly, "Triangulation by Ear Clipping", Geometric Tools, 2002) of
// the polygon projected on the plane of its Newell normal (M. E. Newell's method: the normal whose
// components are twice the signed areas of the polygon's projections on the coordinate planes).
// Plain C++ on doubles, without CGAL: CGAL 5.5's triangulation of a face checks its input by
// preconditions only (corners that coincide once projected, a polygon that crosses itself), which a
// Release build compiles out; here every such polygon is refused before anything is cut.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// A polygon that cannot be triangulated. what() is "face 12 cannot be triangulated: REASON";
/// reason() is REASON alone ("two of its edges cross once projected on its plane", ...).
class PolygonTriangulationError : public std::runtime_error {
 public:
  PolygonTriangulationError(std::size_t face, const std::string& reason)
      : std::runtime_error("face " + std::to_string(face) + " cannot be triangulated: " + reason),
        face_(face),
        reason_(reason) {}

  std::size_t face() const { return face_; }
  const std::string& reason() const { return reason_; }

 private:
  std::size_t face_;
  std::string reason_;
};

/// The triangles of the polygon with the given corners (in order, three or more), as positions
/// into `corners`: n - 2 triangles inside the polygon's boundary, each turning as the polygon does
/// (its normal along the polygon's Newell normal), their projected areas summing to the polygon's.
/// The polygon is projected on the coordinate plane across the dominant axis of its Newell normal.
/// Throws PolygonTriangulationError naming `face` (the file's face id) when the polygon has fewer
/// than three corners, its Newell normal is zero or not finite (collinear corners, or turns that
/// cancel), two corners coincide in the projection (a repeated vertex among them), two of its edges
/// cross or overlap in the projection (not a simple polygon), or no ear is found (a polygon too
/// degenerate for the floating-point tests).
std::vector<std::array<std::size_t, 3>> triangulate_polygon(const std::vector<Vec<3>>& corners,
                                                            std::size_t face);

/// The Newell normal of the polygon: twice its vector area, zero for collinear corners.
Vec<3> newell_normal(const std::vector<Vec<3>>& corners);

}  // namespace shard
