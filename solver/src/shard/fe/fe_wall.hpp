#pragma once
// A rigid plane as an FE part's nodes meet it (docs/solver.md, "FE bodies in a case"): a
// kinematic node-on-rigid-wall contact with the rules of the SPH particles' rigid walls
// (boundaries/kinematic_constraint.hpp, after Hallquist, LS-DYNA Theory Manual, "Rigid walls"),
// with no offset: the nodes are the body's surface, so a node touches the plane when it is on it.
// Before each drift a node whose drift would end behind the plane has its half-step normal
// velocity relative to the wall raised so that it ends on it; after the last half kick a node on
// the plane may not approach it (its normal velocity is at least the wall's). The tangential
// relative velocity is reduced by mu times the normal change, never reversed (Coulomb). The
// impact is inelastic in the normal direction, as for the particles: the approaching normal
// velocity a node had is taken out, not reflected.

#include <string>

#include "shard/core/tensor_types.hpp"

namespace shard {

struct FeWall {
  std::string name;                  ///< its interface-force column ("plane(0)")
  Vec<3> point = Vec<3>::Zero();     ///< m, a point of the plane at t = 0
  Vec<3> normal = Vec<3>::Unit(0);   ///< unit normal, towards the body
  Vec<3> velocity = Vec<3>::Zero();  ///< m/s, the plane's rigid translation
  double friction = 0.0;             ///< Coulomb coefficient mu, >= 0
};

}  // namespace shard
