#include "shard/preprocessor/staggered_fill.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "shard/preprocessor/lattice_fill.hpp"

namespace shard {

namespace {

/// The stress particles of one cell: its centre, or its 2^Dim Gauss points x_c +- dx / (2 sqrt 3).
template <int Dim>
void add_stress_particles(const Vec<Dim>& centre, const Vec<Dim>& spacing, int points_per_direction,
                          std::vector<Vec<Dim>>& stress_x) {
  if (points_per_direction == 1) {
    stress_x.push_back(centre);
    return;
  }
  for (int corner = 0; corner < (1 << Dim); ++corner) {
    Vec<Dim> x = centre;
    for (int d = 0; d < Dim; ++d)
      x[d] += ((corner >> d) & 1 ? 1.0 : -1.0) * spacing[d] / (2.0 * std::sqrt(3.0));
    stress_x.push_back(x);
  }
}

}  // namespace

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
      add_stress_particles(centre, cells.spacing, points_per_direction, fill.stress_x);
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

template <int Dim>
StaggeredFill<Dim> stagger_periodic_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                                        int points_per_direction) {
  StaggeredFill<Dim> box = stagger_box<Dim>(min, max, spacing, points_per_direction);
  StaggeredFill<Dim> cell;
  cell.stress_x = std::move(box.stress_x);
  cell.stress_volume = box.stress_volume;
  cell.spacing = box.spacing;
  const double cell_volume = box.spacing.prod();
  for (const Vec<Dim>& x : box.velocity_x) {
    // stagger_box puts the last layer of nodes exactly on max.
    if ((x.array() == max.array()).any()) continue;
    cell.velocity_x.push_back(x);
    cell.velocity_volume.push_back(cell_volume);
  }
  return cell;
}

template <int Dim>
StaggeredFill<Dim> stagger_cells(const std::function<bool(const Vec<Dim>&)>& inside,
                                 const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                                 int points_per_direction) {
  if (points_per_direction != 1 && points_per_direction != 2)
    throw std::invalid_argument("stagger_cells: 1 or 2 stress particles per cell direction");
  const LatticeFill<Dim> lattice = fill_box<Dim>(min, max, spacing);
  StaggeredFill<Dim> fill;
  fill.spacing = lattice.spacing;
  std::array<long, Dim> cells, nodes;
  long node_total = 1;
  for (int d = 0; d < Dim; ++d) {
    cells[d] = std::lround((max[d] - min[d]) / lattice.spacing[d]);
    nodes[d] = cells[d] + 1;
    node_total *= nodes[d];
  }
  // fill_box lists the cell centres with the first coordinate fastest: cell k has the integer
  // coordinates of its lowest corner node.
  std::vector<long> node_of(static_cast<std::size_t>(node_total), -1);
  const int corners = 1 << Dim;
  const double corner_volume = lattice.particle_volume / corners;
  const double stress_volume =
      points_per_direction == 1 ? lattice.particle_volume : lattice.particle_volume / corners;
  fill.stress_volume = stress_volume;
  std::array<long, Dim> k{};
  for (std::size_t c = 0; c < lattice.x.size(); ++c) {
    const Vec<Dim>& centre = lattice.x[c];
    if (inside(centre)) {
      add_stress_particles(centre, lattice.spacing, points_per_direction, fill.stress_x);
      for (int corner = 0; corner < corners; ++corner) {
        long index = 0, stride = 1;
        Vec<Dim> x;
        for (int d = 0; d < Dim; ++d) {
          const long node = k[d] + ((corner >> d) & 1);
          index += node * stride;
          stride *= nodes[d];
          x[d] = node == nodes[d] - 1 ? max[d]
                                      : min[d] + static_cast<double>(node) * lattice.spacing[d];
        }
        long& id = node_of[static_cast<std::size_t>(index)];
        if (id < 0) {
          id = static_cast<long>(fill.velocity_x.size());
          fill.velocity_x.push_back(x);
          fill.velocity_volume.push_back(0.0);
        }
        fill.velocity_volume[static_cast<std::size_t>(id)] += corner_volume;
      }
    }
    for (int d = 0; d < Dim; ++d) {
      if (++k[d] < cells[d]) break;
      k[d] = 0;
    }
  }
  if (fill.stress_x.empty())
    throw std::invalid_argument("stagger_cells: no lattice cell centre lies in the shape");
  return fill;
}

template StaggeredFill<1> stagger_box(const Vec<1>&, const Vec<1>&, double, int);
template StaggeredFill<2> stagger_box(const Vec<2>&, const Vec<2>&, double, int);
template StaggeredFill<3> stagger_box(const Vec<3>&, const Vec<3>&, double, int);

template StaggeredFill<1> stagger_periodic_box(const Vec<1>&, const Vec<1>&, double, int);
template StaggeredFill<2> stagger_periodic_box(const Vec<2>&, const Vec<2>&, double, int);
template StaggeredFill<3> stagger_periodic_box(const Vec<3>&, const Vec<3>&, double, int);

template StaggeredFill<1> stagger_cells(const std::function<bool(const Vec<1>&)>&, const Vec<1>&,
                                        const Vec<1>&, double, int);
template StaggeredFill<2> stagger_cells(const std::function<bool(const Vec<2>&)>&, const Vec<2>&,
                                        const Vec<2>&, double, int);
template StaggeredFill<3> stagger_cells(const std::function<bool(const Vec<3>&)>&, const Vec<3>&,
                                        const Vec<3>&, double, int);

}  // namespace shard
