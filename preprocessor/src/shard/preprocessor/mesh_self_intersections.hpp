#pragma once
// Self-intersections of a closed triangle mesh: pairs of faces that cross (CGAL 5.5, Polygon Mesh
// Processing, self_intersections: box intersection of the faces' bounding boxes, then exact
// triangle-triangle tests), and their repair by autorefinement (CGAL 5.5's
// experimental::autorefine_and_remove_self_intersections: the faces are cut along their
// intersections and the parts inside the volume removed, leaving the boundary of the union). An
// inside test by ray parity leaves the overlap of two crossing parts hollow, so a self-intersecting
// surface is refused unless repaired (docs/preprocessor.md, "Mesh checks"). Included only by CGAL
// translation units (its types are CGAL's).

#include <cstddef>
#include <utility>
#include <vector>

#include "shard/preprocessor/cgal_surface_mesh.hpp"

namespace shard::cgal {

/// The pairs of faces of the triangle mesh that intersect other than along a shared edge or
/// vertex, by face index; faces of no area (which CGAL reports paired with themselves) are left
/// out. Precondition: every face a triangle.
std::vector<std::pair<std::size_t, std::size_t>> self_intersecting_faces(const Mesh& mesh);

/// Cuts the faces along their intersections and removes the parts that lie inside the volume;
/// true when every self-intersection could be removed. Precondition: a closed triangle mesh.
bool autorefine_self_intersections(Mesh& mesh);

/// Removes faces of no area by collapsing edges and flipping (CGAL's remove_degenerate_faces);
/// returns how many faces the mesh lost.
std::size_t remove_flat_faces(Mesh& mesh);

}  // namespace shard::cgal
