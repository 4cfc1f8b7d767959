#pragma once
// Particles on a regular lattice inside primitive shapes.

#include <array>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// A filled region: particle centres and the volume each particle represents.
template <int Dim>
struct LatticeFill {
  std::vector<Vec<Dim>> x;
  double particle_volume = 0.0;  ///< m^Dim; x.size() * particle_volume = the exact shape volume
  Vec<Dim> spacing;              ///< lattice spacing actually used in each direction
};

/// A box [min, max] filled on a cubic lattice at (about) the requested spacing, one particle at
/// the centre of each lattice cell. The number of cells per direction is round(L / spacing) (at
/// least 1) and the spacing is adjusted to fit, so the particle volumes add up to the box volume
/// exactly and two boxes that share a face have particles spacing/2 from it on both sides. With
/// even_count[d] the count along d is the nearest even number (lattice_point_count), so that the
/// box's mid-plane normal to d lies between two layers (a symmetry plane through its centre).
template <int Dim>
LatticeFill<Dim> fill_box(const Vec<Dim>& min, const Vec<Dim>& max, double spacing,
                          const std::array<bool, 3>& even_count = {false, false, false});

}  // namespace shard
