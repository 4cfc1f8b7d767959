#pragma once
// A crack at the start of a run, cut into the bonds of the pair damage.

#include <limits>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// A crack at the start (damage/pair_damage.hpp, break_bonds_crossing): the bonds whose initial
/// positions lie on the two sides of the plane through `point` with normal `normal`, crossing it
/// within `extent` of `point` (infinite: the whole plane, a pre-cut body; finite: a crack of
/// that half-length in 2D, a penny crack of that radius in 3D).
template <int Dim>
struct InitialCrack {
  Vec<Dim> point = Vec<Dim>::Zero();                        ///< m
  Vec<Dim> normal = Vec<Dim>::Zero();                       ///< any length > 0
  double extent = std::numeric_limits<double>::infinity();  ///< m
};

}  // namespace shard
