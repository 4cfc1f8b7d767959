#pragma once
// The two staggered particle sets of the stress-point formulation (formulations/stress_point.hpp)
// in a box: velocity particles on the nodes of a lattice that spans the box, faces included (so
// that a clamped face is clamped exactly, as an FE mesh's nodes), and stress particles at the
// centres of its cells (or their Gauss points). The lattice is that of fill_box (round(L / spacing)
// cells per direction). Other shapes: the lattice cells inside them (stagger_cells).

#include <functional>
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

/// The staggered sets of a periodic cell [min, max) (boundaries/periodic_boundary.hpp, periodic
/// along every axis): stagger_box's, less the nodes on the upper faces, which are the images of
/// those on the lower ones; every node left has a whole cell's volume, so that both sets' volumes
/// add up to the cell's. The periodic boundaries' images give the nodes of the upper faces.
template <int Dim>
StaggeredFill<Dim> stagger_periodic_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                                        int points_per_direction = 1);

/// The staggered sets of any shape: the cells of the lattice laid over [min, max] as fill_box
/// lays it whose centres `inside` accepts, as the elements of a voxel mesh; velocity particles
/// on their corner nodes (each with the lumped volume, cell volume / 2^Dim from each kept cell
/// it is a corner of) and stress particles in them as stress_box places them. The body is the
/// union of the kept cells (a staircase of the shape's boundary): both sets' volumes add up to
/// the cells' volume. For a box [min, max] it equals stagger_box. Throws std::invalid_argument
/// when no cell is kept, as stagger_box does for its arguments.
template <int Dim>
StaggeredFill<Dim> stagger_cells(const std::function<bool(const Vec<Dim>&)>& inside,
                                 const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                                 int points_per_direction = 1);

}  // namespace shard
