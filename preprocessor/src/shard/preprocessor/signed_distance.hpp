#pragma once
// A closed surface seen as a level set: the signed distance phi(x) to it, negative inside, and its
// gradient, the unit outward normal of the closest surface point. What the body-fitted particle
// relaxation (particle_relaxation.hpp) takes the body's surface as (Zhu, Zhang & Hu 2021, Comput.
// Phys. Commun. 258, 107276, section 2.2: the level set of the geometry).

#include "shard/core/tensor_types.hpp"

namespace shard {

class SignedDistance {
 public:
  virtual ~SignedDistance() = default;
  /// phi(x), m: the distance to the closest point of the surface, negative inside. Sets normal to
  /// the unit outward normal there (grad phi). Called from several threads at once.
  virtual double operator()(const Vec<3>& x, Vec<3>& normal) const = 0;
};

}  // namespace shard
