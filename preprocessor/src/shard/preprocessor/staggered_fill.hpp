#pragma once
// The two staggered particle sets of the stress-point formulation (formulations/stress_point.hpp)
// in a box: velocity particles on the nodes of a lattice that spans the box, faces included (so
// that a clamped face is clamped exactly, as an FE mesh's nodes), and stress particles at the
// centres of its cells. The lattice is that of fill_box (round(L / spacing) cells per direction).

#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

template <int Dim>
struct StaggeredFill {
  std::vector<Vec<Dim>> velocity_x;     ///< nodes
  std::vector<double> velocity_volume;  ///< lumped nodal volume: sum of cell volume / 2^Dim
  std::vector<Vec<Dim>> stress_x;       ///< cell centres
  double stress_volume = 0.0;           ///< cell volume; stress_x.size() cells fill the box
  Vec<Dim> spacing = Vec<Dim>::Zero();  ///< lattice spacing used in each direction
};

/// The staggered sets of the box [min, max] at about `spacing`; both sets' volumes add up to the
/// box volume exactly. points_per_direction 1: one stress particle at each cell centre; 2: 2^Dim
/// at the cell's Gauss points (x_c +- dx / (2 sqrt 3) in each direction, a quarter (2D) of the
/// cell volume each), which no velocity pattern symmetric about the cell centre escapes.
template <int Dim>
StaggeredFill<Dim> stagger_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                               int points_per_direction = 1);

}  // namespace shard
