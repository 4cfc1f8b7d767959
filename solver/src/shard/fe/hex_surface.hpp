#pragma once
// The surface of a mesh of hexahedra: the element faces that belong to one element only
// (docs/solver.md, "SPH-FE contact"). Each face is a quadrilateral of four nodes ordered
// counter-clockwise seen from outside the mesh, so that (x_1 - x_0) x (x_2 - x_1) points out of
// it. With the node order of fe/hex_mesh.hpp the six faces of an element, outward, are
//   zeta = -1: 0 3 2 1    zeta = +1: 4 5 6 7    eta = -1: 0 1 5 4
//   xi = +1:   1 2 6 5    eta = +1:  2 3 7 6    xi = -1:  3 0 4 7.

#include <array>
#include <cstdint>
#include <vector>

#include "shard/fe/hex_mesh.hpp"

namespace shard {

/// A boundary face: its four nodes (outward order) and the element it belongs to.
struct HexFace {
  std::array<std::int32_t, 4> nodes{};
  std::int32_t element = 0;
};

/// The faces of the mesh's elements that no other element shares, in element order and, within
/// an element, in the order above.
std::vector<HexFace> hex_boundary_faces(const HexMesh& mesh);

}  // namespace shard
