#include "shard/preprocessor/staggered_fill.hpp"

#include <array>

#include "shard/preprocessor/lattice_fill.hpp"

namespace shard {

template <int Dim>
StaggeredFill<Dim> stagger_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing) {
  const LatticeFill<Dim> cells = fill_box<Dim>(min, max, spacing);
  StaggeredFill<Dim> fill;
  fill.stress_x = cells.x;
  fill.stress_volume = cells.particle_volume;
  fill.spacing = cells.spacing;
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

template StaggeredFill<1> stagger_box(const Vec<1>&, const Vec<1>&, double);
template StaggeredFill<2> stagger_box(const Vec<2>&, const Vec<2>&, double);
template StaggeredFill<3> stagger_box(const Vec<3>&, const Vec<3>&, double);

}  // namespace shard
