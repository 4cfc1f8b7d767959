#pragma once
// A planar shape's outline (plane strain): the boundary of a 2D mesh as closed polylines, oriented
// with the region on their left, so that outer boundaries run counter-clockwise and holes
// clockwise. What a relaxed fill of a 2D geometry file takes as its surface (outline_distance.hpp,
// docs/preprocessor.md, "Relaxed fill").

#include <vector>

#include "shard/preprocessor/area_mesh.hpp"

namespace shard {

struct PlanarOutline {
  /// m: each loop's vertices in order, the last joined to the first (no vertex repeated).
  std::vector<std::vector<Vec<2>>> loops;
};

/// The edges of mesh used by exactly one cell, each oriented as its cell runs (reversed for a
/// clockwise cell, so that the cell lies on its left), chained into closed loops. Throws
/// std::invalid_argument, naming the node, when a boundary node has other than one edge leaving
/// it and one arriving (two outlines touching at a node, or a cell folded over its neighbours),
/// or when the mesh has no boundary.
PlanarOutline outline_of(const AreaMesh& mesh);

/// The area the outline encloses, m^2, by Green's theorem: (1/2) sum over its edges a -> b of
/// a x b (positive for counter-clockwise outer loops, the holes' clockwise loops subtracting).
double enclosed_area(const PlanarOutline& outline);

}  // namespace shard
