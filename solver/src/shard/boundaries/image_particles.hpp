#pragma once
// The image (ghost) particles of the symmetry planes (symmetry_plane.hpp) and the periodic
// boundaries (periodic_boundary.hpp). They are appended to the particle arrays, after the real
// particles, for the neighbour search and the rate evaluation only, and removed before anything
// else sees the particles (Simulation): time integration, boundary constraints, the time-step
// vote, diagnostics and output work on the real particles.
//
// The images are those of boundary_images.hpp, of the real particles' current positions; an
// image is its source with every field copied, its position mapped as a point (Q x + t), its
// vector fields as vectors (Q u) and its tensor fields as tensors (Q A Q^T). The layer must cover
// what the real particles' rates read: the neighbours' state within one kernel support, and what
// the neighbours computed from theirs (summation density, the corrected gradients of CNSPH, the
// stress particles' stencils) within two; the Simulation takes what the formulation says it reads
// (Formulation::supports_read) and the Verlet skin.
//
// The sources are picked again at each rebuild of the pair list and kept in between; select()
// first moves the real particles that left a periodic cell back into it by whole periods.
// refresh() writes the images from the sources' current state.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shard/boundaries/boundary_images.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class ImageParticles {
 public:
  ImageParticles() = default;
  /// Images across `planes` and `periodic` for a particle set of real_count real particles.
  /// Throws std::invalid_argument for boundaries whose images do not close (BoundaryImages).
  ImageParticles(std::vector<SymmetryPlane<Dim>> planes,
                 std::vector<PeriodicBoundary<Dim>> periodic, std::size_t real_count);

  bool active() const { return boundaries_.active(); }
  const std::vector<SymmetryPlane<Dim>>& planes() const { return boundaries_.planes(); }
  const std::vector<PeriodicBoundary<Dim>>& periodic() const { return boundaries_.periodic(); }
  std::size_t real_count() const { return real_count_; }
  std::size_t ghost_count() const { return images_.size(); }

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
  /// real_count() + ghost_count() if the images were removed). Parallel over the images.
  void refresh(Particles<Dim>& p) const;
  /// Writes the images' entries of a vector field of p (such as the accelerations, once forces
  /// that act on the real particles only are in) from their sources': mirrored across a plane,
  /// unchanged by a translation. field has real_count() + ghost_count() entries.
  void refresh_vectors(std::vector<Vec<Dim>>& field) const;
  /// Drops the images: p keeps its real particles.
  void remove(Particles<Dim>& p) const { p.resize(real_count_); }

  /// The real particle that image g is the image of.
  std::size_t source(std::size_t g) const { return images_.source[g]; }
  /// The map that makes image g from its source.
  const ImageMap<Dim>& map(std::size_t g) const { return images_.map_of(g); }
  /// Puts the image selection of the last rebuild under `prefix`, and takes it back.
  void save_state(StateArchive& archive, const std::string& prefix) const {
    archive.put_value(prefix + "real_count", real_count_);
    images_.save_state(archive, prefix);
  }
  void restore_state(const StateArchive& archive, const std::string& prefix) {
    real_count_ = archive.get_value<std::size_t>(prefix + "real_count");
    images_.restore_state(archive, prefix);
  }

 private:
  BoundaryImages<Dim> boundaries_;
  std::size_t real_count_ = 0;
  ImageSet<Dim> images_;  ///< picked at the last select()
};

extern template class ImageParticles<1>;
extern template class ImageParticles<2>;
extern template class ImageParticles<3>;

}  // namespace shard
