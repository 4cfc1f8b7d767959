#pragma once
// A closed surface (2D: a closed outline) seen as a level set: the signed distance phi(x) to it,
// negative inside, and its gradient, the unit outward normal of the closest surface point. What the
// body-fitted particle relaxation (particle_relaxation.hpp) takes the body's surface as (Zhu, Zhang
// & Hu 2021, Comput. Phys. Commun. 258, 107276, section 2.2: the level set of the geometry).

#include "shard/core/tensor_types.hpp"

namespace shard {

/// In Dim = 2 (a planar body's outline) or 3 dimensions.
template <int Dim>
class BasicSignedDistance {
 public:
  virtual ~BasicSignedDistance() = default;
  /// phi(x), m: the distance to the closest point of the surface, negative inside. Sets normal to
  /// the unit outward normal there (grad phi). Called from several threads at once.
  virtual double operator()(const Vec<Dim>& x, Vec<Dim>& normal) const = 0;
};

using SignedDistance = BasicSignedDistance<3>;
/// A planar body's outline (plane strain, 2D).
using PlanarSignedDistance = BasicSignedDistance<2>;

}  // namespace shard
