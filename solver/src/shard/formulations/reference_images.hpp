#pragma once
// A capability of a formulation whose particles interact over bonds of its own reference
// configuration (total-lagrangian): the Simulation's image particles, picked again at every
// rebuild of the pair list, cannot serve it, so it mirrors its reference across the symmetry
// planes itself and reads only the real particles. The Simulation asks the formulation for it
// once, at its construction, when the model has symmetry planes or periodic boundaries.

#include <cstddef>
#include <span>

#include "shard/boundaries/symmetry_plane.hpp"

namespace shard {

template <int Dim>
class ReferenceImages {
 public:
  virtual ~ReferenceImages() = default;
  /// Called once before the first rate evaluation: the first `real_count` particles are the real
  /// ones, and the image particles that the Simulation appends after them
  /// (boundaries/image_particles.hpp) are mirrored across `planes`. Throws std::invalid_argument
  /// when the formulation cannot serve the model's periodic boundaries (`periodic`).
  virtual void set_image_boundaries(std::span<const SymmetryPlane<Dim>> planes, bool periodic,
                                    std::size_t real_count) = 0;
};

}  // namespace shard
