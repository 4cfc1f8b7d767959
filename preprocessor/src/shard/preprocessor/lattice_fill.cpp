#include "shard/preprocessor/lattice_fill.hpp"

#include <cmath>
#include <stdexcept>

#include "shard/preprocessor/lattice_points.hpp"

namespace shard {

template <int Dim>
LatticeFill<Dim> fill_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                          const std::array<bool, 3>& even_count) {
  if (!(spacing > 0.0)) throw std::invalid_argument("fill_box: spacing must be > 0");
  LatticeFill<Dim> fill;
  std::array<long, Dim> cells;
  long total = 1;
  fill.particle_volume = 1.0;
  for (int d = 0; d < Dim; ++d) {
    const double length = max[d] - min[d];
    if (!(length > 0.0)) throw std::invalid_argument("fill_box: max must exceed min");
    cells[d] = lattice_point_count(length, spacing, even_count[static_cast<std::size_t>(d)]);
    fill.spacing[d] = length / static_cast<double>(cells[d]);
    fill.particle_volume *= fill.spacing[d];
    total *= cells[d];
  }
  fill.x.reserve(static_cast<std::size_t>(total));
  std::array<long, Dim> k{};
  for (long n = 0; n < total; ++n) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d)
      x[d] = min[d] + (static_cast<double>(k[d]) + 0.5) * fill.spacing[d];
    fill.x.push_back(x);
    for (int d = 0; d < Dim; ++d) {
      if (++k[d] < cells[d]) break;
      k[d] = 0;
    }
  }
  return fill;
}

template LatticeFill<1> fill_box(const Vec<1>&, const Vec<1>&, double, const std::array<bool, 3>&);
template LatticeFill<2> fill_box(const Vec<2>&, const Vec<2>&, double, const std::array<bool, 3>&);
template LatticeFill<3> fill_box(const Vec<3>&, const Vec<3>&, double, const std::array<bool, 3>&);

}  // namespace shard
