#pragma once
// The image (ghost) particles of the symmetry planes (symmetry_plane.hpp) and the periodic
// boundaries (periodic_boundary.hpp). They are appended to the particle arrays, after the real
// particles, for the neighbour search and the rate evaluation only, and removed before anything
// else sees the particles (Simulation): time integration, boundary constraints, the time-step
// vote, diagnostics and output work on the real particles.
//
// Every real particle within `layer` of a symmetry plane is mirrored across it, and every real
// particle within `layer` of a periodic boundary's face is translated by one period to beyond
// the other face. The images are made in turn, symmetry planes first, then periodic boundaries;
// the sources of each are the real particles and the images of the earlier ones, so two
// perpendicular boundaries also get the corner images. A mirror image is its source with every
// field copied, its position mirrored as a point, its vector fields as vectors (R u) and its
// tensor fields as tensors (R A R); a periodic image is its source translated, every other field
// copied. The layer must cover what the real particles' rates read: the neighbours' state within
// one kernel support, and what the neighbours computed from theirs (summation density, the
// corrected gradients of CNSPH, the stress particles' stencils) within two; the Simulation takes
// what the formulation says it reads (Formulation::supports_read) and the Verlet skin.
//
// The sources are picked again at each rebuild of the pair list and kept in between; select()
// first moves the real particles that left a periodic cell back into it by whole periods.
// refresh() writes the images from the sources' current state.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "shard/boundaries/periodic_boundary.hpp"
#include "shard/boundaries/symmetry_plane.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class ImageParticles {
 public:
  ImageParticles() = default;
  /// Images across `planes` and `periodic` for a particle set of real_count real particles.
  /// Throws std::invalid_argument for a normal that is not a unit vector, two planes that are
  /// neither parallel nor perpendicular (their images would not close), two parallel planes with
  /// the same normal (one of them would model nothing, or they coincide), a period that is not
  /// positive, or a periodic direction that is not perpendicular to every plane's normal and to
  /// the other periodic directions.
  ImageParticles(std::vector<SymmetryPlane<Dim>> planes,
                 std::vector<PeriodicBoundary<Dim>> periodic, std::size_t real_count);

  bool active() const { return !planes_.empty() || !periodic_.empty(); }
  const std::vector<SymmetryPlane<Dim>>& planes() const { return planes_; }
  const std::vector<PeriodicBoundary<Dim>>& periodic() const { return periodic_; }
  std::size_t real_count() const { return real_count_; }
  std::size_t ghost_count() const { return source_.size(); }

  /// Moves the real particles of p back into every periodic cell (wrap), then picks the sources
  /// within layer (m) of each plane and face from them (images in p are dropped first) and
  /// appends their images. Throws std::runtime_error, naming the particle id, when a real
  /// particle is on or behind a plane, when two facing planes are closer than the layer, and
  /// when a period is not longer than the layer.
  void select(Particles<Dim>& p, double layer);
  /// Throws std::runtime_error, naming the particle id and the plane, when a real particle of p
  /// is on or behind a plane (select() checks this too).
  void check_sides(const Particles<Dim>& p) const;
  /// Writes the images of the current sources from the real particles' state (p grows to
  /// real_count() + ghost_count() if the images were removed).
  void refresh(Particles<Dim>& p) const;
  /// Writes the images' entries of a vector field of p (such as the accelerations, once forces
  /// that act on the real particles only are in) from their sources': mirrored across a plane,
  /// unchanged by a translation. field has real_count() + ghost_count() entries.
  void refresh_vectors(std::vector<Vec<Dim>>& field) const;
  /// Drops the images: p keeps its real particles.
  void remove(Particles<Dim>& p) const { p.resize(real_count_); }

  /// The source of image g: a real particle (< real_count()) or an earlier image.
  std::size_t source(std::size_t g) const { return source_[g]; }
  /// The transform that makes image g: k < planes().size() mirrors across plane k; otherwise
  /// periodic boundary (k - planes().size()) / 2 translates by +L n (even) or -L n (odd).
  int transform(std::size_t g) const { return transform_[g]; }

 private:
  /// The image of point x under transform k.
  Vec<Dim> image_point(int k, const Vec<Dim>& x) const;

  std::vector<SymmetryPlane<Dim>> planes_;
  std::vector<PeriodicBoundary<Dim>> periodic_;
  std::size_t real_count_ = 0;
  std::vector<std::uint32_t> source_;    ///< per image: index in the particle arrays
  std::vector<std::uint8_t> transform_;  ///< per image: see transform()
  std::vector<Vec<Dim>> ghost_x_;        ///< scratch of select(): the images' positions
};

extern template class ImageParticles<1>;
extern template class ImageParticles<2>;
extern template class ImageParticles<3>;

}  // namespace shard
