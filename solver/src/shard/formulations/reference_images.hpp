#pragma once
// A capability of a formulation whose particles interact over bonds of its own reference
// configuration (total-lagrangian): the Simulation's image particles, picked again at every
// rebuild of the pair list, cannot serve it, so it takes the images of its reference across the
// symmetry planes itself (boundaries/boundary_images.hpp) and reads only the real particles. The
// Simulation asks the formulation for it once, at its construction, when the model has symmetry
// planes; what such a formulation cannot serve (periodic boundaries) it refuses before
// (simulation/image_boundary_limits.hpp).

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
  /// (boundaries/image_particles.hpp) are mirrored across `planes`.
  virtual void set_image_boundaries(std::span<const SymmetryPlane<Dim>> planes,
                                    std::size_t real_count) = 0;
};

}  // namespace shard
