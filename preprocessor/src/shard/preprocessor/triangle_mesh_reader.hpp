#pragma once
// Triangle meshes from STL, OBJ and PLY files through CGAL 5.5's polygon soup readers
// (CGAL::IO::read_polygon_soup) and from OFF files through Shard's own reader (off_file.hpp), in
// two modes that share the reading and its checks (readable, non-empty, vertex indices in range):
// closed meshes that bound a volume (a manifold surface, no boundary edges) for bodies, and open
// surfaces (any triangles: sheets, non-manifold edges) for rigid walls. One of the two
// translation units that include CGAL.

#include <filesystem>

#include "shard/preprocessor/triangle_mesh_check.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

/// Whether the file is one for CGAL by its extension (.stl .obj .off .ply).
bool is_triangle_mesh_file(const std::filesystem::path& file);

/// Reads the file in its own units, triangulating polygonal faces (polygon_triangulation.hpp: each
/// triangle keeps its polygon's file face id for messages) and orienting the triangles outwards,
/// after the mesh checks (triangle_mesh_check.hpp, mesh_self_intersections.hpp). Throws
/// GeometryError when the file is missing, unreadable (truncated, not of its format), empty, or
/// fails a check: boundary edges ("STL has 4 boundary edges: not a closed surface (faces 10 at
/// (0.33, 0.67, 1), ...)"), non-manifold edges or vertices, faces turned against their
/// neighbours, a non-orientable component, a polygon that cannot be triangulated ("OBJ has a face
/// that cannot be triangulated: face 5, ..."), self-intersections, or no volume enclosed. With
/// repair, faces are reoriented, non-manifold sheets separated, faces of no area removed and
/// self-intersections autorefined; what was changed goes to *report (when given), and what cannot
/// be repaired (holes, a non-orientable surface, intersections autorefinement leaves) is refused.
TriangleSurface read_triangle_mesh_file(const std::filesystem::path& file, bool repair = false,
                                        MeshRepairReport* report = nullptr);

/// Reads the file in its own units as an open surface (a rigid wall, rigid_surface.hpp): its
/// triangles as they are, not required to be closed, manifold or consistently oriented; duplicate
/// vertices merged, polygons of more than three vertices triangulated (polygon_triangulation.hpp).
/// Degenerate triangles are kept (the rigid surface refuses them, naming them). Throws
/// GeometryError as read_triangle_mesh_file for a missing, unreadable or empty file, and for a face
/// that cannot be triangulated ("OBJ face 3 cannot be triangulated: its edges 0 and 2 ... cross
/// ...").
TriangleSurface read_open_triangle_mesh_file(const std::filesystem::path& file);

}  // namespace shard
