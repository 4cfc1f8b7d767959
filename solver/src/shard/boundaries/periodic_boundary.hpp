#pragma once
// A periodic boundary: the model repeats with period L along the unit direction n, so a particle
// that leaves through the face (x - x0) . n = L comes back through the face (x - x0) . n = 0, and
// the particles next to one face are the neighbours of those next to the other. The particles
// within reach of each face are copied, translated by -L n or +L n, beyond the other face
// (boundaries/image_particles.hpp): the images of an infinite periodic medium, so every SPH sum
// is that of the periodic problem (Libersky, Petschek, Carney, Hipp & Allahdadi 1993,
// J. Comput. Phys. 109, 67, section 3, the ghost particles of periodic and reflecting
// boundaries). A translation leaves vectors and tensors as they are.

#include <cmath>

#include "shard/core/tensor_types.hpp"

namespace shard {

template <int Dim>
struct PeriodicBoundary {
  Vec<Dim> point = Vec<Dim>::Zero();    ///< m, a point of the lower face
  Vec<Dim> normal = Vec<Dim>::Unit(0);  ///< unit vector along the period
  double period = 0.0;                  ///< m, L

  /// The coordinate of x along the period (m): in [0, L) inside the periodic cell.
  double coordinate(const Vec<Dim>& x) const { return (x - point).dot(normal); }
  /// L n: a particle at x has images at x + L n and x - L n.
  Vec<Dim> translation() const { return period * normal; }
  /// x moved by a whole number of periods into the cell along n: its coordinate in [0, L), or a
  /// round-off below 0 where moving it up would round it onto the upper face (a coordinate of
  /// -1e-19 plus L is L). The images (image_particles.hpp) take a coordinate below 0 as next to
  /// the lower face, never one of L or more.
  Vec<Dim> wrap(const Vec<Dim>& x) const {
    const double periods = std::floor(coordinate(x) / period);
    if (periods == 0.0) return x;
    Vec<Dim> wrapped = x - periods * translation();
    if (!(coordinate(wrapped) < period)) wrapped -= translation();
    return wrapped;
  }
};

}  // namespace shard
