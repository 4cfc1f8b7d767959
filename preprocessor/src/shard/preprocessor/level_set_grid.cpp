#include "shard/preprocessor/level_set_grid.hpp"

#include <algorithm>

namespace shard {

template <int Dim>
BasicLevelSetGrid<Dim>::BasicLevelSetGrid(const BasicSignedDistance<Dim>& surface,
                                          const Vec<Dim>& min, const Vec<Dim>& max, double step)
    : grid_(min, max, step) {
  const std::size_t n = grid_.size();
  phi_.resize(n);
  outside_.resize(n);
  shift_.resize(n);
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::ptrdiff_t node = 0; node < count; ++node) {
    const auto k = static_cast<std::size_t>(node);
    Vec<Dim> normal;
    const double phi = surface(grid_.node(k), normal);
    phi_[k] = phi;
    const double fraction = std::clamp(0.5 + phi / step, 0.0, 1.0);
    outside_[k] = static_cast<float>(fraction);
    const double along = fraction > 0.0 && fraction < 1.0 ? 0.5 * (0.5 * step - phi) : 0.0;
    shift_[k] = (along * normal).template cast<float>();
  }
}

template <int Dim>
double BasicLevelSetGrid<Dim>::distance(const Vec<Dim>& x, Vec<Dim>& normal) const {
  Vec<Dim> gradient;
  const double phi = grid_.interpolate(phi_, x, &gradient);
  const double g = gradient.norm();
  normal = g > 0.0 ? Vec<Dim>(gradient / g) : Vec<Dim>(Vec<Dim>::Unit(Dim - 1));
  return phi;
}

template class BasicLevelSetGrid<2>;
template class BasicLevelSetGrid<3>;

}  // namespace shard
