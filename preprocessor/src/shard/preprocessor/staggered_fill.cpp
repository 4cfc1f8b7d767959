#include "shard/preprocessor/staggered_fill.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "shard/preprocessor/lattice_fill.hpp"

namespace shard {

template <int Dim>
StaggeredFill<Dim> stagger_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                               int points_per_direction) {
  if (points_per_direction != 1 && points_per_direction != 2)
    throw std::invalid_argument("stagger_box: 1 or 2 stress particles per cell direction");
  const LatticeFill<Dim> cells = fill_box<Dim>(min, max, spacing);
  StaggeredFill<Dim> fill;
  fill.spacing = cells.spacing;
  if (points_per_direction == 1) {
    fill.stress_x = cells.x;
    fill.stress_volume = cells.particle_volume;
  } else {
    const int corners = 1 << Dim;
    fill.stress_volume = cells.particle_volume / corners;
    for (const Vec<Dim>& centre : cells.x)
      for (int corner = 0; corner < corners; ++corner) {
        Vec<Dim> x = centre;
        for (int d = 0; d < Dim; ++d)
          x[d] += ((corner >> d) & 1 ? 1.0 : -1.0) * cells.spacing[d] / (2.0 * std::sqrt(3.0));
        fill.stress_x.push_back(x);
      }
  }
  std::array<long, Dim> nodes;
  long total = 1;
  for (int d = 0; d < Dim; ++d) {
    nodes[d] = std::lround((max[d] - min[d]) / cells.spacing[d]) + 1;
    total *= nodes[d];
  }
  std::array<long, Dim> k{};
  for (long n = 0; n < total; ++n) {
    Vec<Dim> x;
    double volume = 1.0;
    for (int d = 0; d < Dim; ++d) {
      const bool face = k[d] == 0 || k[d] == nodes[d] - 1;
      x[d] = k[d] == nodes[d] - 1 ? max[d] : min[d] + static_cast<double>(k[d]) * cells.spacing[d];
      volume *= face ? 0.5 * cells.spacing[d] : cells.spacing[d];
    }
    fill.velocity_x.push_back(x);
    fill.velocity_volume.push_back(volume);
    for (int d = 0; d < Dim; ++d) {
      if (++k[d] < nodes[d]) break;
      k[d] = 0;
    }
  }
  return fill;
}

template StaggeredFill<1> stagger_box(const Vec<1>&, const Vec<1>&, double, int);
template StaggeredFill<2> stagger_box(const Vec<2>&, const Vec<2>&, double, int);
template StaggeredFill<3> stagger_box(const Vec<3>&, const Vec<3>&, double, int);

}  // namespace shard
