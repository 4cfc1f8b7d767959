#pragma once
// A first-order volume mesh (linear tetrahedra and trilinear hexahedra) as plain data, as Gmsh
// gives it: the cells of a mesh-based fill (one particle per cell) and, through its boundary, the
// surface a lattice fill tests against.

#include <array>
#include <vector>

#include "shard/core/tensor_types.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

/// Node numbering as in Gmsh and VTK: a tetrahedron (0, 1, 2, 3) with 3 on the positive side of
/// the face (0, 1, 2); a hexahedron with the bottom face (0, 1, 2, 3) counter-clockwise seen from
/// above and the top face (4, 5, 6, 7) over it (Gmsh reference manual, section "Node ordering").
struct VolumeMesh {
  std::vector<Vec<3>> nodes;
  std::vector<std::array<int, 4>> tetrahedra;
  std::vector<std::array<int, 8>> hexahedra;

  std::size_t cell_count() const { return tetrahedra.size() + hexahedra.size(); }
};

/// The volume and centroid of one cell.
struct CellMoments {
  double volume = 0.0;  ///< signed: negative for an inverted cell
  Vec<3> centroid = Vec<3>::Zero();
};

/// A linear tetrahedron: V = (b - a) . ((c - a) x (d - a)) / 6, centroid the mean of the nodes.
CellMoments tetrahedron_moments(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, const Vec<3>& d);

/// A trilinear hexahedron: V = int det J and x_c = int x det J / V over the reference cube, by
/// 2 x 2 x 2 Gauss quadrature, which is exact here (det J is at most quadratic and x det J at
/// most cubic in each reference coordinate), so warped faces are handled exactly.
CellMoments hexahedron_moments(const std::array<Vec<3>, 8>& x);

/// The moments of every cell, tetrahedra first, then hexahedra.
std::vector<CellMoments> cell_moments(const VolumeMesh& mesh);

/// The sum of the cell volumes.
double mesh_volume(const VolumeMesh& mesh);

/// The boundary of the mesh: the faces that belong to one cell only, oriented outwards, each
/// quadrilateral split into two triangles. Only the nodes used by boundary faces are kept.
TriangleSurface boundary_surface(const VolumeMesh& mesh);

}  // namespace shard
