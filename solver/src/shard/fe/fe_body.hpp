#pragma once
// An FE body of a model (a case's [[bodies]] entry with discretisation = "fe", docs/case-file.md):
// its name, its mesh of 8-node hexahedra in the initial state and its material. The Simulation
// steps it as a HexSolid (fe/fe_parts.hpp); it meets the SPH bodies a [[contacts]] entry pairs
// it with (fe/particle_face_contact.hpp).

#include <cstdint>
#include <string>

#include "shard/fe/hex_mesh.hpp"

namespace shard {

struct FeBody {
  std::string name;  ///< the body's name, unique among the case's bodies
  /// The mesh at t = 0: x = X the initial positions, v the initial velocities (a, m are set by
  /// HexSolid).
  HexMesh mesh;
  std::int32_t material = 0;  ///< index into Model::materials, for every element
};

}  // namespace shard
