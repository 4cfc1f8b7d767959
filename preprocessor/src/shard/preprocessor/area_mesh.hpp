#pragma once
// A first-order 2D mesh (linear triangles and bilinear quadrangles in the x-y plane) as plain data:
// the cells of a mesh fill of a plane-strain body, one particle per cell.

#include <array>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// Node numbering as in Gmsh: counter-clockwise seen from +z for a positive area.
struct AreaMesh {
  std::vector<Vec<2>> nodes;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<int, 4>> quadrangles;

  std::size_t cell_count() const { return triangles.size() + quadrangles.size(); }
};

/// The area and centroid of one cell.
struct AreaMoments {
  double area = 0.0;  ///< signed: negative for a clockwise cell
  Vec<2> centroid = Vec<2>::Zero();
};

/// A linear triangle: A = ((b - a) x (c - a)) / 2, centroid the mean of the nodes.
AreaMoments triangle_moments(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c);

/// A bilinear quadrangle: A = int det J and x_c = int x det J / A over the reference square, by
/// 2 x 2 Gauss quadrature, exact here (det J is linear and x det J quadratic in each coordinate).
AreaMoments quadrangle_moments(const std::array<Vec<2>, 4>& x);

/// The moments of every cell, triangles first, then quadrangles.
std::vector<AreaMoments> cell_moments(const AreaMesh& mesh);

}  // namespace shard
