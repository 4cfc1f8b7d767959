#pragma once
// The images that symmetry planes (symmetry_plane.hpp) and periodic boundaries
// (periodic_boundary.hpp) give a set of points: which points have an image, where it lies, and
// how the image carries its source's fields (Libersky, Petschek, Carney, Hipp & Allahdadi 1993,
// J. Comput. Phys. 109, 67, section 3: ghost particles of reflecting and periodic boundaries).
// The one image mechanism of the solver, with two users:
// - the image particles of the current configuration (image_particles.hpp), picked again at each
//   rebuild of the pair list, which every formulation and package sees;
// - total-lagrangian SPH's reference images (formulations/total_lagrangian.hpp), picked once in
//   the reference configuration, because its bonds are the reference's.
//
// Every point within `layer` of a symmetry plane (on its modelled side) gets an image mirrored
// across it, and every point within `layer` of a periodic boundary's face an image translated by
// one period to beyond the other face. The boundaries act in turn, symmetry planes first, then
// periodic boundaries; the candidates of each are the points and the images made before it, so
// two perpendicular boundaries also give the corner images. Each image is one affine map of a
// real point, x' = Q x + t, a composition of the reflections R = I - 2 n n^T (t = 2 (x0 . n) n)
// and the translations (Q = I, t = +-L n) that made it: a vector u maps to Q u and a tensor A to
// Q A Q^T. Q is orthogonal, so lengths, angles and the tensor's invariants are kept.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/boundaries/periodic_boundary.hpp"
#include "shard/boundaries/symmetry_plane.hpp"
#include "shard/core/state_archive.hpp"
#include "shard/core/tensor_types.hpp"

namespace shard {

/// The map x' = Q x + t of one image from its real source.
template <int Dim>
struct ImageMap {
  Mat<Dim> Q = Mat<Dim>::Identity();  ///< orthogonal: a product of reflections
  Vec<Dim> t = Vec<Dim>::Zero();      ///< m

  Vec<Dim> point(const Vec<Dim>& x) const { return Q * x + t; }
  Vec<Dim> vector(const Vec<Dim>& u) const { return Q * u; }
  Mat<Dim> tensor(const Mat<Dim>& a) const { return Q * a * Q.transpose(); }
};

/// The images of a set of points: image g is maps[map[g]] of the real point source[g], at
/// position[g]. The images come in the order they were made (planes first, then periodic
/// boundaries), and there are few distinct maps (at most 2^planes 3^periodic), so each image
/// holds an index into them.
template <int Dim>
struct ImageSet {
  std::vector<std::uint32_t> source;  ///< per image: the index of its real point
  std::vector<std::uint8_t> map;      ///< per image: the index of its map in maps
  std::vector<Vec<Dim>> position;     ///< per image: its position, m
  std::vector<ImageMap<Dim>> maps;

  std::size_t size() const { return source.size(); }
  const ImageMap<Dim>& map_of(std::size_t g) const { return maps[map[g]]; }
  void clear();
  /// Puts the images (the selection of the last rebuild) under `prefix`, and takes them back.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);
};

/// Symmetry planes and periodic boundaries, checked to close: what picks the images.
template <int Dim>
class BoundaryImages {
 public:
  BoundaryImages() = default;
  /// Throws std::invalid_argument for a normal that is not a unit vector, two planes that are
  /// neither parallel nor perpendicular (their images would not close), two parallel planes with
  /// the same normal (one of them would model nothing, or they coincide), a period that is not
  /// positive, a periodic direction that is not perpendicular to every plane's normal and to the
  /// other periodic directions, or more than 255 boundary transforms.
  BoundaryImages(std::vector<SymmetryPlane<Dim>> planes,
                 std::vector<PeriodicBoundary<Dim>> periodic);

  bool active() const { return !planes_.empty() || !periodic_.empty(); }
  const std::vector<SymmetryPlane<Dim>>& planes() const { return planes_; }
  const std::vector<PeriodicBoundary<Dim>>& periodic() const { return periodic_; }

  /// Throws std::runtime_error when two facing planes are closer than `layer` (m) (the images of
  /// one would need images in the other) or a period is not longer than it.
  void check_layer(double layer) const;
  /// Replaces images with those of `points` (the real ones) within `layer` (m) of each plane and
  /// face. A point on or behind a plane gets no image of it.
  void select(std::span<const Vec<Dim>> points, double layer, ImageSet<Dim>& images) const;

 private:
  /// The map of boundary transform k: k < planes().size() mirrors across plane k; otherwise
  /// periodic boundary (k - planes().size()) / 2 translates by +L n (even) or -L n (odd).
  ImageMap<Dim> transform(int k) const;

  std::vector<SymmetryPlane<Dim>> planes_;
  std::vector<PeriodicBoundary<Dim>> periodic_;
};

extern template struct ImageSet<1>;
extern template struct ImageSet<2>;
extern template struct ImageSet<3>;
extern template class BoundaryImages<1>;
extern template class BoundaryImages<2>;
extern template class BoundaryImages<3>;

}  // namespace shard
