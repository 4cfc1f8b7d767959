#pragma once
// The topology checks a triangle mesh file's faces must pass before a body is filled from them
// (docs/preprocessor.md, "Mesh checks"): every edge shared by exactly two faces (no hole, no
// non-manifold edge), one fan of faces around every vertex (no non-manifold vertex), and the two
// faces of every edge traversing it in opposite directions (consistent orientation). A surface
// that fails one of them does not bound a volume, and an inside test by ray parity fills it wrongly
// or not at all. Plain C++ on vertex indices (no CGAL), so that it is cheap to compile and test;
// the self-intersection check, which needs exact geometry, is in mesh_self_intersections.hpp.

#include <cstddef>
#include <string>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// Polygons of a mesh file after duplicate points are merged: vertex indices into points, and
/// for each polygon the index of its face in the file (0-based, the file's order) for messages.
struct IndexedPolygons {
  std::vector<Vec<3>> points;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> face_ids;
};

/// One check a mesh fails: its name, how many edges, vertices, faces or pairs fail it, and the
/// first few faces concerned (file ids) with their centroids.
struct MeshFault {
  std::string check;               ///< "boundary edges", "non-manifold edges", ...
  std::string description;         ///< "not a closed surface", ...
  std::size_t count = 0;           ///< of the things named by `check`
  std::vector<std::size_t> faces;  ///< up to kMeshFaultFaces file face ids
  std::vector<Vec<3>> positions;   ///< their centroids, in file units
};

/// The file id of a face made by a repair (no face of the file); messages call it "a new face".
inline constexpr std::size_t kMeshFaultNewFace = static_cast<std::size_t>(-1);

/// How many faces a fault's message names.
inline constexpr std::size_t kMeshFaultFaces = 4;

/// What the cleaning of the polygons removed (not faults: a file format's way of storing faces).
struct PolygonCleaning {
  std::size_t degenerate_faces = 0;  ///< polygons of fewer than 3 distinct vertices
  std::size_t duplicate_faces = 0;   ///< polygons on the same vertices as an earlier one
  std::size_t shared_faces = 0;      ///< pairs of polygons two touching parts share, removed
  std::size_t unused_points = 0;     ///< points no polygon uses any more
};

/// Removes consecutive repeats of a vertex in each polygon, polygons left with fewer than three
/// vertices, polygons on the same vertex set as an earlier one and points no polygon uses;
/// face_ids follow the polygons kept. A repeat in the opposite orientation is, with
/// `remove_shared_faces`, a face where two parts touch (each part's outward face), and both go:
/// the union has no face there. Otherwise (and for a repeat in the same orientation) the first
/// is kept.
PolygonCleaning clean_polygons(IndexedPolygons& polygons, bool remove_shared_faces = false);

/// The topology of the polygons: the faults found (empty for a closed, manifold, consistently
/// oriented surface) and, when the only orientation fault is a minority of faces turned against
/// their neighbours, the positions (into polygons.faces) of those faces.
struct TopologyCheck {
  std::vector<MeshFault> faults;
  std::vector<std::size_t> faces_to_flip;  ///< reversing these orients every component consistently
  bool orientable = true;                  ///< false: some component cannot be oriented at all
};

/// Checks non-manifold edges (shared by more than two faces), non-manifold vertices (their faces
/// form more than one fan), boundary edges (one face: a hole) and the orientation (both faces of
/// an edge traverse it the same way); the orientation only where the edges are manifold.
TopologyCheck check_topology(const IndexedPolygons& polygons);

/// "STL has 4 boundary edges: not a closed surface (faces 10 at (0.5, 0.33, 1), ...)".
std::string describe(const MeshFault& fault, const std::string& format);

/// The centroid of polygon k, for messages.
Vec<3> polygon_centroid(const IndexedPolygons& polygons, std::size_t k);

/// What --repair (case key repair = true) changed in a mesh, by kind.
struct MeshRepairReport {
  std::size_t merged_points = 0;     ///< duplicate points merged (every STL corner is one)
  std::size_t degenerate_faces = 0;  ///< polygons without three distinct vertices, removed
  std::size_t duplicate_faces = 0;   ///< repeated polygons, removed
  std::size_t shared_faces = 0;      ///< faces two touching parts shared, removed with their repeat
  std::size_t split_vertices = 0;    ///< points duplicated to separate non-manifold sheets
  std::size_t reoriented_faces = 0;  ///< faces turned to agree with their neighbours
  std::size_t flat_faces = 0;        ///< faces of no area, removed by collapsing edges
  std::size_t self_intersections = 0;  ///< pairs of crossing faces before autorefinement
  /// Parts moved apart before autorefinement so that where they touched they cross in general
  /// position (faces in one plane, an edge or a corner on a face), and the largest move, in the
  /// file's units (1e-6 of its bounding-box diagonal per part).
  std::size_t moved_parts = 0;
  double largest_move = 0.0;
  /// Parts that crossed others with their faces turned inward, turned outward before
  /// autorefinement (which would take them for cavities).
  std::size_t turned_parts = 0;
  /// Parts that, moved apart, lay wholly inside another part, and were removed: the union of the
  /// parts has them already (kept, they would have been taken for cavities).
  std::size_t absorbed_parts = 0;
  std::size_t faces_after = 0;  ///< triangles of the repaired surface

  /// "merged 36 duplicate points, reoriented 1 face, ..." (only the kinds that changed), or
  /// "nothing to repair".
  std::string summary() const;
};

}  // namespace shard
