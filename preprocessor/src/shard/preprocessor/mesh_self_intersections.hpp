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

/// The pairs (of those given, by face index) whose faces do not cross in general position: a
/// corner of one (other than a corner they share) lies in the other's plane, as where faces
/// overlap in one plane or an edge or a corner of one lies on the other (an exact predicate).
/// CGAL 5.5's autorefinement fails on such contacts: on 400 sets of boxes with corners on a grid
/// (faces in one plane, edges on faces, corners on edges), 84 failed its assertions (Visitor.h:768
/// `insert_ok`, Triangulation_2.h `vaa != vbb`, intersection_impl.h `!f2f3_segments.empty()`,
/// predicates.h `!coplanar(...)`, Constrained_triangulation_2.h `s == LEFT_TURN`) or threw
/// "Non-handled triple intersection", and a Release build, without the assertions, segfaulted on
/// 30 of them. Every one of the 84 has such a pair; an edge of one face that crosses an edge of
/// the other (two boxes [0, 1]^3 and [0.5, 1.5]^3, whose edges cross the other's diagonals) is
/// left to CGAL, which handles it.
std::vector<std::pair<std::size_t, std::size_t>> degenerate_crossings(
    const Mesh& mesh, const std::vector<std::pair<std::size_t, std::size_t>>& pairs);

/// Cuts the faces along their intersections and removes the parts that lie inside the volume;
/// true when every self-intersection could be removed. Precondition: a closed triangle mesh
/// without faces of no area whose crossings are all in general position (degenerate_crossings
/// empty). CGAL's own failures (an exception in Release for a triple intersection; its
/// assertions, where they are compiled in) are thrown on as std::runtime_error with CGAL's
/// message.
bool autorefine_self_intersections(Mesh& mesh);

/// Removes faces of no area by collapsing edges and flipping (CGAL's remove_degenerate_faces);
/// returns how many faces the mesh lost.
std::size_t remove_flat_faces(Mesh& mesh);

}  // namespace shard::cgal
