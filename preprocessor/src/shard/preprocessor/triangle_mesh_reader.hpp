#pragma once
// Closed triangle meshes from STL, OBJ, OFF and PLY files through CGAL 5.5's polygon soup readers
// (CGAL::IO::read_polygon_soup), checked to bound a volume: readable, non-empty, a manifold
// surface, closed (no boundary edges). One of the two translation units that include CGAL.

#include <filesystem>

#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

/// Whether the file is one for CGAL by its extension (.stl .obj .off .ply).
bool is_triangle_mesh_file(const std::filesystem::path& file);

/// Reads the file in its own units, triangulating polygonal faces and orienting the triangles
/// outwards. Throws GeometryError when the file is missing, unreadable (truncated, not of its
/// format), empty, not a manifold surface, not closed ("STL has 12 boundary edges: not a closed
/// surface") or encloses no volume.
TriangleSurface read_triangle_mesh_file(const std::filesystem::path& file);

}  // namespace shard
