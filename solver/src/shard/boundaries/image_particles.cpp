#include "shard/boundaries/image_particles.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace shard {

namespace {
constexpr double kDirectionTolerance = 1e-9;

bool is_unit(const auto& v) {
  return std::abs(v.norm() - 1.0) < kDirectionTolerance;
}
}  // namespace

template <int Dim>
ImageParticles<Dim>::ImageParticles(std::vector<SymmetryPlane<Dim>> planes,
                                    std::vector<PeriodicBoundary<Dim>> periodic,
                                    std::size_t real_count)
    : planes_(std::move(planes)), periodic_(std::move(periodic)), real_count_(real_count) {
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
Vec<Dim> ImageParticles<Dim>::image_point(int k, const Vec<Dim>& x) const {
  const int planes = static_cast<int>(planes_.size());
  if (k < planes) return planes_[k].mirror_point(x);
  const PeriodicBoundary<Dim>& boundary = periodic_[(k - planes) / 2];
  return (k - planes) % 2 == 0 ? Vec<Dim>(x + boundary.translation())
                               : Vec<Dim>(x - boundary.translation());
}

template <int Dim>
void ImageParticles<Dim>::select(Particles<Dim>& p, double layer) {
  remove(p);
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    for (std::size_t l = 0; l < k; ++l) {
      // Facing parallel planes: the ghosts of one would need images in the other.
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

  check_sides(p);
  for (const PeriodicBoundary<Dim>& boundary : periodic_)
    for (std::size_t i = 0; i < real_count_; ++i)
      p.x[i] = boundary.wrap(p.x[i]);
  source_.clear();
  transform_.clear();
  ghost_x_.clear();
  // Candidates: the real particles and the images made before `candidates` was taken.
  const auto add_images = [&](int k, std::size_t candidates, auto within) {
    if (candidates > std::numeric_limits<std::uint32_t>::max())
      throw std::runtime_error("more particles and images than a 32-bit source index holds");
    for (std::size_t s = 0; s < candidates; ++s) {
      const Vec<Dim> x = s < real_count_ ? p.x[s] : ghost_x_[s - real_count_];
      if (!within(x)) continue;
      source_.push_back(static_cast<std::uint32_t>(s));
      transform_.push_back(static_cast<std::uint8_t>(k));
      ghost_x_.push_back(image_point(k, x));
    }
  };
  int k = 0;
  for (const SymmetryPlane<Dim>& plane : planes_)
    add_images(k++, real_count_ + source_.size(), [&](const Vec<Dim>& x) {
      const double d = plane.distance(x);
      return d > 0.0 && d < layer;
    });
  for (const PeriodicBoundary<Dim>& boundary : periodic_) {
    // Next to the lower face: an image one period up; next to the upper face: one period down.
    // Both passes take the same candidates, so the first's images (beyond the upper face, by
    // their coordinate or by round-off just below it) are never translated back.
    const std::size_t candidates = real_count_ + source_.size();
    add_images(k++, candidates, [&](const Vec<Dim>& x) { return boundary.coordinate(x) < layer; });
    add_images(k++, candidates,
               [&](const Vec<Dim>& x) { return boundary.coordinate(x) > boundary.period - layer; });
  }
  refresh(p);
}

template <int Dim>
void ImageParticles<Dim>::check_sides(const Particles<Dim>& p) const {
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const SymmetryPlane<Dim>& plane = planes_[k];
    std::size_t behind = real_count_;
    for (std::size_t i = 0; i < real_count_ && behind == real_count_; ++i)
      if (!(plane.distance(p.x[i]) > 0.0)) behind = i;
    if (behind != real_count_) {
      std::ostringstream message;
      message << "particle id " << p.id[behind] << " is on or behind symmetry plane " << k
              << " (distance " << plane.distance(p.x[behind]) << " m)";
      throw std::runtime_error(message.str());
    }
  }
}

template <int Dim>
void ImageParticles<Dim>::refresh(Particles<Dim>& p) const {
  const std::size_t n = real_count_ + source_.size();
  if (p.size() != n) p.resize(n);
  const int planes = static_cast<int>(planes_.size());
  // Images in order: a corner image's source (an earlier image) is written before it.
  p.for_each_field([&](const FieldInfo& info, auto& array) {
    using T = typename std::decay_t<decltype(array)>::value_type;
    const bool is_position = static_cast<const void*>(&array) == static_cast<const void*>(&p.x);
    for (std::size_t g = 0; g < source_.size(); ++g) {
      const T& value = array[source_[g]];
      T& ghost = array[real_count_ + g];
      const int k = transform_[g];
      if (k >= planes) {  // a translation: only the position changes
        if constexpr (std::is_same_v<T, Vec<Dim>>) {
          ghost = is_position ? image_point(k, value) : value;
        } else {
          ghost = value;
        }
        continue;
      }
      const SymmetryPlane<Dim>& plane = planes_[k];
      if constexpr (std::is_same_v<T, Vec<Dim>>) {
        // In 1D Vec<1> and Mat<1> are one type: the field's rank decides.
        if (info.rank == FieldRank::vector) {
          ghost = is_position ? plane.mirror_point(value) : plane.mirror_vector(value);
        } else if constexpr (Dim == 1) {
          ghost = plane.mirror_tensor(value);
        } else {
          ghost = value;
        }
      } else if constexpr (std::is_same_v<T, Mat<Dim>>) {
        ghost = plane.mirror_tensor(value);
      } else {
        ghost = value;
      }
    }
  });
}

template <int Dim>
void ImageParticles<Dim>::refresh_vectors(std::vector<Vec<Dim>>& field) const {
  const int planes = static_cast<int>(planes_.size());
  for (std::size_t g = 0; g < source_.size(); ++g) {  // a corner image's source comes first
    const int k = transform_[g];
    const Vec<Dim>& value = field[source_[g]];
    field[real_count_ + g] = k < planes ? planes_[k].mirror_vector(value) : value;
  }
}

template class ImageParticles<1>;
template class ImageParticles<2>;
template class ImageParticles<3>;

}  // namespace shard
