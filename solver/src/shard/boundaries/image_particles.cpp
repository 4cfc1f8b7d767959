#include "shard/boundaries/image_particles.hpp"

#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "shard/core/parallel.hpp"

namespace shard {

template <int Dim>
ImageParticles<Dim>::ImageParticles(std::vector<SymmetryPlane<Dim>> planes,
                                    std::vector<PeriodicBoundary<Dim>> periodic,
                                    std::size_t real_count)
    : boundaries_(std::move(planes), std::move(periodic)), real_count_(real_count) {}

template <int Dim>
void ImageParticles<Dim>::select(Particles<Dim>& p, double layer) {
  remove(p);
  boundaries_.check_layer(layer);
  check_sides(p);
  for (const PeriodicBoundary<Dim>& boundary : boundaries_.periodic())
    for (std::size_t i = 0; i < real_count_; ++i)
      p.x[i] = boundary.wrap(p.x[i]);
  boundaries_.select(std::span<const Vec<Dim>>(p.x.data(), real_count_), layer, images_);
  refresh(p);
}

template <int Dim>
void ImageParticles<Dim>::check_sides(const Particles<Dim>& p) const {
  const auto& planes = boundaries_.planes();
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const SymmetryPlane<Dim>& plane = planes[k];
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
  const std::size_t images = images_.size();
  if (p.size() != real_count_ + images) p.resize(real_count_ + images);
  // Every image's source is a real particle, so the images are independent of each other.
  p.for_each_field([&](const FieldInfo& info, auto& array) {
    using T = typename std::decay_t<decltype(array)>::value_type;
    const bool is_position = static_cast<const void*>(&array) == static_cast<const void*>(&p.x);
#pragma omp parallel for schedule(static) if (parallel_worth(images))
    for (std::size_t g = 0; g < images; ++g) {
      const T& value = array[images_.source[g]];
      T& image = array[real_count_ + g];
      const ImageMap<Dim>& map = images_.map_of(g);
      if constexpr (std::is_same_v<T, Vec<Dim>>) {
        // In 1D Vec<1> and Mat<1> are one type: the field's rank decides.
        if (is_position) {
          image = map.point(value);
        } else if (info.rank == FieldRank::vector) {
          image = map.vector(value);
        } else if constexpr (Dim == 1) {
          image = info.rank == FieldRank::tensor ? map.tensor(value) : value;
        } else {
          image = value;
        }
      } else if constexpr (std::is_same_v<T, Mat<Dim>>) {
        image = map.tensor(value);
      } else {
        image = value;
      }
    }
  });
}

template <int Dim>
void ImageParticles<Dim>::refresh_vectors(std::vector<Vec<Dim>>& field) const {
  const std::size_t images = images_.size();
#pragma omp parallel for schedule(static) if (parallel_worth(images))
  for (std::size_t g = 0; g < images; ++g)
    field[real_count_ + g] = images_.map_of(g).vector(field[images_.source[g]]);
}

template class ImageParticles<1>;
template class ImageParticles<2>;
template class ImageParticles<3>;

}  // namespace shard
