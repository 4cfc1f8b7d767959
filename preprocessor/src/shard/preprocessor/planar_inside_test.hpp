#pragma once
// Which points of the x-y plane lie inside a 2D mesh's region: the even-odd rule along each row
// of points (a horizontal ray crosses the region's boundary edges an odd number of times from an
// inside point; O'Rourke, Computational Geometry in C, 2nd ed., section 7.4). Edges are counted
// when the row's y lies in [y_low, y_high), so a row through a vertex counts it once.

#include <cstdint>
#include <span>
#include <vector>

#include "shard/preprocessor/area_mesh.hpp"

namespace shard {

/// The edges that belong to one cell only: the region's outer boundary and its holes.
std::vector<std::array<Vec<2>, 2>> boundary_edges(const AreaMesh& mesh);

/// 1 for each point inside the region bounded by edges, 0 outside. Points with equal y are
/// classified together (one sort of the crossings per row), so a lattice costs O(rows x edges).
std::vector<std::uint8_t> classify_inside(std::span<const std::array<Vec<2>, 2>> edges,
                                          std::span<const Vec<2>> points);

}  // namespace shard
