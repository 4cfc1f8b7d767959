#pragma once
// An FE body of a model (a case's [[bodies]] entry with discretisation = "fe", docs/case-file.md):
// its name, its mesh of 8-node hexahedra in the initial state, its material, and the boundary
// conditions on its nodes (docs/solver.md, "FE bodies in a case"). The Simulation steps it as a
// HexSolid (fe/fe_parts.hpp); it meets the SPH bodies a [[contacts]] entry pairs it with
// (fe/particle_face_contact.hpp).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shard/fe/fe_wall.hpp"
#include "shard/fe/hex_mesh.hpp"

namespace shard {

/// Nodes of an FE body whose velocity components are prescribed, constant in time (a "fixed" or
/// "prescribed-velocity" entry, or a symmetry plane's normal component): HexSolid::
/// prescribe_velocity.
struct FeNodeVelocity {
  /// Its interface-force column (the reaction, "prescribed(0)"); empty: not reported (symmetry
  /// planes).
  std::string name;
  std::vector<std::int32_t> nodes;
  Vec<3> velocity = Vec<3>::Zero();                  ///< m/s
  std::array<bool, 3> components{true, true, true};  ///< which components are prescribed
};

/// The nodes' geometric tolerance of the case builder (a node is in a region or on a plane
/// within it), as a fraction of the body's smallest element edge (fe/hex_mesh.hpp,
/// smallest_edge): far above the round-off of the mesh's coordinates, far below an edge.
inline constexpr double kFeNodeTolerance = 1e-3;

struct FeBody {
  std::string name;  ///< the body's name, unique among the case's bodies
  /// The mesh at t = 0: x = X the initial positions, v the initial velocities (a, m are set by
  /// HexSolid).
  HexMesh mesh;
  std::int32_t material = 0;               ///< index into Model::materials, for every element
  std::vector<FeNodeVelocity> prescribed;  ///< in the case's order; later sets must agree
  std::vector<FeWall> walls;               ///< the rigid planes acting on the body
};

}  // namespace shard
