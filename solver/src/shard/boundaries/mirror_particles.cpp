#include "shard/boundaries/mirror_particles.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace shard {

namespace {
constexpr double kDirectionTolerance = 1e-9;
}  // namespace

template <int Dim>
MirrorParticles<Dim>::MirrorParticles(std::vector<SymmetryPlane<Dim>> planes,
                                      std::size_t real_count)
    : planes_(std::move(planes)), real_count_(real_count) {
  if (planes_.size() > 255) throw std::invalid_argument("more than 255 symmetry planes");
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const double length = planes_[k].normal.norm();
    if (!(std::abs(length - 1.0) < kDirectionTolerance))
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
}

template <int Dim>
void MirrorParticles<Dim>::select(Particles<Dim>& p, double layer) {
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
  check_sides(p);
  source_.clear();
  plane_.clear();
  ghost_x_.clear();
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const SymmetryPlane<Dim>& plane = planes_[k];
    const std::size_t candidates = real_count_ + source_.size();
    for (std::size_t s = 0; s < candidates; ++s) {
      const Vec<Dim> x = s < real_count_ ? p.x[s] : ghost_x_[s - real_count_];
      const double d = plane.distance(x);
      if (!(d > 0.0 && d < layer)) continue;
      source_.push_back(static_cast<std::uint32_t>(s));
      plane_.push_back(static_cast<std::uint8_t>(k));
      ghost_x_.push_back(plane.mirror_point(x));
    }
  }
  refresh(p);
}

template <int Dim>
void MirrorParticles<Dim>::check_sides(const Particles<Dim>& p) const {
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
void MirrorParticles<Dim>::refresh(Particles<Dim>& p) const {
  const std::size_t n = real_count_ + source_.size();
  if (p.size() != n) p.resize(n);
  // Ghosts in order: a corner ghost's source (an earlier ghost) is written before it.
  p.for_each_field([&](const FieldInfo& info, auto& array) {
    using T = typename std::decay_t<decltype(array)>::value_type;
    const bool is_position = static_cast<const void*>(&array) == static_cast<const void*>(&p.x);
    for (std::size_t g = 0; g < source_.size(); ++g) {
      const T& value = array[source_[g]];
      T& ghost = array[real_count_ + g];
      const SymmetryPlane<Dim>& plane = planes_[plane_[g]];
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

template class MirrorParticles<1>;
template class MirrorParticles<2>;
template class MirrorParticles<3>;

}  // namespace shard
