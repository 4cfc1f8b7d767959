#pragma once
// The mirrored (ghost) particles of the symmetry planes (symmetry_plane.hpp). They are appended
// to the particle arrays, after the real particles, for the neighbour search and the rate
// evaluation only, and removed before anything else sees the particles (Simulation): time
// integration, boundary constraints, the time-step vote, diagnostics and output work on the real
// particles.
//
// Every real particle within `layer` of a plane is a source; for each plane in turn the sources
// are the real particles and the ghosts of the earlier planes, so two perpendicular planes also
// get the corner images. A ghost is its source with every field copied, its position mirrored as
// a point, its vector fields as vectors (R u) and its tensor fields as tensors (R A R). The
// layer must cover what the real particles' rates read: the neighbours' state within one kernel
// support, and what the neighbours computed from theirs (summation density, the corrected
// gradients of CNSPH) within two; the Simulation takes what the formulation says it reads
// (Formulation::supports_read) and the Verlet skin.
//
// The sources are picked again at each rebuild of the pair list and kept in between; refresh()
// writes the ghosts from the sources' current state.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "shard/boundaries/symmetry_plane.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class MirrorParticles {
 public:
  MirrorParticles() = default;
  /// Mirrors across `planes` for a particle set of real_count real particles. Throws
  /// std::invalid_argument for a normal that is not a unit vector, two planes that are neither
  /// parallel nor perpendicular (their images would not close), or two parallel planes with the
  /// same normal (one of them would model nothing, or they coincide).
  MirrorParticles(std::vector<SymmetryPlane<Dim>> planes, std::size_t real_count);

  bool active() const { return !planes_.empty(); }
  const std::vector<SymmetryPlane<Dim>>& planes() const { return planes_; }
  std::size_t real_count() const { return real_count_; }
  std::size_t ghost_count() const { return source_.size(); }

  /// Picks the sources within layer (m) of each plane from the real particles of p (ghosts in p
  /// are dropped first) and appends their ghosts. Throws std::runtime_error, naming the particle
  /// id, when a real particle is on or behind a plane, and when two facing planes are closer
  /// than the layer.
  void select(Particles<Dim>& p, double layer);
  /// Throws std::runtime_error, naming the particle id and the plane, when a real particle of p
  /// is on or behind a plane (select() checks this too).
  void check_sides(const Particles<Dim>& p) const;
  /// Writes the ghosts of the current sources from the real particles' state (p grows to
  /// real_count() + ghost_count() if the ghosts were removed).
  void refresh(Particles<Dim>& p) const;
  /// Drops the ghosts: p keeps its real particles.
  void remove(Particles<Dim>& p) const { p.resize(real_count_); }

  /// The source of ghost g: a real particle (< real_count()) or an earlier ghost.
  std::size_t source(std::size_t g) const { return source_[g]; }
  /// The plane that mirrors ghost g.
  int plane(std::size_t g) const { return plane_[g]; }

 private:
  std::vector<SymmetryPlane<Dim>> planes_;
  std::size_t real_count_ = 0;
  std::vector<std::uint32_t> source_;  ///< per ghost: index in the particle arrays
  std::vector<std::uint8_t> plane_;    ///< per ghost: index in planes_
  std::vector<Vec<Dim>> ghost_x_;      ///< scratch of select(): the ghosts' positions
};

extern template class MirrorParticles<1>;
extern template class MirrorParticles<2>;
extern template class MirrorParticles<3>;

}  // namespace shard
