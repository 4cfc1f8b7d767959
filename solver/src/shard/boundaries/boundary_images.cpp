#include "shard/boundaries/boundary_images.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace shard {

namespace {
constexpr double kDirectionTolerance = 1e-9;
constexpr std::uint8_t kNoMap = 255;  ///< the parent of a real point: the identity

bool is_unit(const auto& v) {
  return std::abs(v.norm() - 1.0) < kDirectionTolerance;
}
}  // namespace

template <int Dim>
void ImageSet<Dim>::clear() {
  source.clear();
  map.clear();
  position.clear();
  maps.clear();
}

template <int Dim>
BoundaryImages<Dim>::BoundaryImages(std::vector<SymmetryPlane<Dim>> planes,
                                    std::vector<PeriodicBoundary<Dim>> periodic)
    : planes_(std::move(planes)), periodic_(std::move(periodic)) {
  if (planes_.size() + 2 * periodic_.size() > 255)
    throw std::invalid_argument(
        "more than 255 image transforms (symmetry planes and twice the "
        "periodic boundaries)");
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    if (!is_unit(planes_[k].normal))
      throw std::invalid_argument("symmetry plane " + std::to_string(k) +
                                  ": the normal is not a unit vector");
    for (std::size_t l = 0; l < k; ++l) {
      const double cosine = std::abs(planes_[k].normal.dot(planes_[l].normal));
      if (cosine > kDirectionTolerance && cosine < 1.0 - kDirectionTolerance)
        throw std::invalid_argument("symmetry planes " + std::to_string(l) + " and " +
                                    std::to_string(k) +
                                    " are neither parallel nor perpendicular: their mirror images "
                                    "do not close");
      if (planes_[k].normal.dot(planes_[l].normal) > 1.0 - kDirectionTolerance)
        throw std::invalid_argument("symmetry planes " + std::to_string(l) + " and " +
                                    std::to_string(k) +
                                    " are parallel with the same normal: one of them models "
                                    "nothing (or they coincide)");
    }
  }
  for (std::size_t k = 0; k < periodic_.size(); ++k) {
    const std::string name = "periodic boundary " + std::to_string(k);
    if (!is_unit(periodic_[k].normal))
      throw std::invalid_argument(name + ": the normal is not a unit vector");
    if (!(periodic_[k].period > 0.0) || !std::isfinite(periodic_[k].period))
      throw std::invalid_argument(name + ": the period must be positive");
    // A periodic direction along a plane's normal would repeat the mirror image itself; one
    // oblique to another would not tile space with the product of the two translations.
    for (std::size_t l = 0; l < planes_.size(); ++l)
      if (std::abs(periodic_[k].normal.dot(planes_[l].normal)) > kDirectionTolerance)
        throw std::invalid_argument(name + " is not perpendicular to symmetry plane " +
                                    std::to_string(l) + "'s normal");
    for (std::size_t l = 0; l < k; ++l)
      if (std::abs(periodic_[k].normal.dot(periodic_[l].normal)) > kDirectionTolerance)
        throw std::invalid_argument(name + " is not perpendicular to periodic boundary " +
                                    std::to_string(l));
  }
}

template <int Dim>
void BoundaryImages<Dim>::check_layer(double layer) const {
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    for (std::size_t l = 0; l < k; ++l) {
      // Facing parallel planes: the images of one would need images in the other.
      if (planes_[k].normal.dot(planes_[l].normal) < -1.0 + kDirectionTolerance &&
          planes_[l].distance(planes_[k].point) < layer)
        throw std::runtime_error(
            "symmetry planes " + std::to_string(l) + " and " + std::to_string(k) + " are " +
            std::to_string(planes_[l].distance(planes_[k].point)) +
            " m apart, less than the mirrored layer (" + std::to_string(layer) + " m)");
    }
  }
  for (std::size_t k = 0; k < periodic_.size(); ++k)
    if (!(periodic_[k].period > layer)) {
      std::ostringstream message;
      message << "periodic boundary " << k << " (along " << periodic_[k].normal.transpose()
              << "): the period, " << periodic_[k].period
              << " m, is not longer than the layer of images the rates read, " << layer
              << " m (the formulation's kernel supports of 2 h and the Verlet skin): make the "
                 "cell longer along it, or the spacing finer";
      throw std::runtime_error(message.str());
    }
}

template <int Dim>
ImageMap<Dim> BoundaryImages<Dim>::transform(int k) const {
  const int planes = static_cast<int>(planes_.size());
  if (k < planes) {
    const SymmetryPlane<Dim>& plane = planes_[k];
    // The mirror point of x is R x + 2 (x0 . n) n.
    return {plane.reflection(), 2.0 * plane.point.dot(plane.normal) * plane.normal};
  }
  const PeriodicBoundary<Dim>& boundary = periodic_[(k - planes) / 2];
  const Vec<Dim> shift = boundary.translation();
  return {Mat<Dim>::Identity(), (k - planes) % 2 == 0 ? shift : Vec<Dim>(-shift)};
}

template <int Dim>
void BoundaryImages<Dim>::select(std::span<const Vec<Dim>> points, double layer,
                                 ImageSet<Dim>& images) const {
  images.clear();
  const std::size_t n = points.size();
  // The maps made so far, by (the parent's map, the boundary transform) that composed them.
  std::vector<std::pair<std::uint8_t, int>> made;
  const auto composed = [&](std::uint8_t parent, int k) -> std::uint8_t {
    for (std::size_t m = 0; m < made.size(); ++m)
      if (made[m] == std::pair{parent, k}) return static_cast<std::uint8_t>(m);
    if (made.size() >= kNoMap)
      throw std::runtime_error("more than 254 distinct image maps of the boundaries");
    const ImageMap<Dim> boundary = transform(k);
    if (parent == kNoMap) {
      images.maps.push_back(boundary);
    } else {
      const ImageMap<Dim>& first = images.maps[parent];
      images.maps.push_back({boundary.Q * first.Q, Vec<Dim>(boundary.Q * first.t + boundary.t)});
    }
    made.emplace_back(parent, k);
    return static_cast<std::uint8_t>(made.size() - 1);
  };
  // Candidates: the real points and the images made before `candidates` was taken.
  const auto add_images = [&](int k, std::size_t candidates, auto within) {
    if (candidates > std::numeric_limits<std::uint32_t>::max())
      throw std::runtime_error("more points and images than a 32-bit source index holds");
    for (std::size_t s = 0; s < candidates; ++s) {
      const bool real = s < n;
      const Vec<Dim>& x = real ? points[s] : images.position[s - n];
      if (!within(x)) continue;
      const std::uint32_t root = real ? static_cast<std::uint32_t>(s) : images.source[s - n];
      const std::uint8_t map = composed(real ? kNoMap : images.map[s - n], k);
      images.source.push_back(root);
      images.map.push_back(map);
      images.position.push_back(images.maps[map].point(points[root]));
    }
  };
  int k = 0;
  for (const SymmetryPlane<Dim>& plane : planes_)
    add_images(k++, n + images.size(), [&](const Vec<Dim>& x) {
      const double d = plane.distance(x);
      return d > 0.0 && d < layer;
    });
  for (const PeriodicBoundary<Dim>& boundary : periodic_) {
    // Next to the lower face: an image one period up; next to the upper face: one period down.
    // Both passes take the same candidates, so the first's images (beyond the upper face, by
    // their coordinate or by round-off just below it) are never translated back.
    const std::size_t candidates = n + images.size();
    add_images(k++, candidates, [&](const Vec<Dim>& x) { return boundary.coordinate(x) < layer; });
    add_images(k++, candidates,
               [&](const Vec<Dim>& x) { return boundary.coordinate(x) > boundary.period - layer; });
  }
}

template <int Dim>
void ImageSet<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "source", source);
  archive.put(prefix + "map", map);
  archive.put(prefix + "position", position);
  std::vector<Mat<Dim>> Q(maps.size());
  std::vector<Vec<Dim>> t(maps.size());
  for (std::size_t k = 0; k < maps.size(); ++k) {
    Q[k] = maps[k].Q;
    t[k] = maps[k].t;
  }
  archive.put(prefix + "map_Q", Q);
  archive.put(prefix + "map_t", t);
}

template <int Dim>
void ImageSet<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "source", source);
  archive.get(prefix + "map", map);
  archive.get(prefix + "position", position);
  std::vector<Mat<Dim>> Q;
  std::vector<Vec<Dim>> t;
  archive.get(prefix + "map_Q", Q);
  archive.get(prefix + "map_t", t);
  if (Q.size() != t.size())
    throw StateArchiveError("state entry " + prefix + "map_t: not one per map");
  maps.resize(Q.size());
  for (std::size_t k = 0; k < maps.size(); ++k) {
    maps[k].Q = Q[k];
    maps[k].t = t[k];
  }
}

template struct ImageSet<1>;
template struct ImageSet<2>;
template struct ImageSet<3>;
template class BoundaryImages<1>;
template class BoundaryImages<2>;
template class BoundaryImages<3>;

}  // namespace shard
