#pragma once
// What `shard fill` will hold, estimated from the loaded geometry before the fill: the particles
// (shape volume over the volume of a lattice point, or the cells of the volume mesh) and the
// memory of the fill. A lattice fill classifies every lattice point of the shape's bounding box
// (shape_fill.hpp: the candidates, 24 bytes each, and their inside flags, 1 byte) and keeps the
// points inside (24 bytes, up to twice that while the vector grows), each with its volume (8
// bytes), and the particle set writer copies the positions once more (24 bytes); a mesh fill holds
// each cell's moments (32 bytes) beside the particles; a relaxed fill is the cubic lattice's and
// the relaxation's work arrays (124 bytes a particle, particle_relaxation.hpp).

#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/memory_check.hpp"
#include "shard/preprocessor/shape_fill.hpp"

namespace shard {

struct FillEstimate {
  double particles = 0.0;
  double bytes = 0.0;
};

/// The estimate of fill_shape(geometry, method, spacing) and of writing its particle set.
FillEstimate estimate_fill(const Geometry& geometry, FillMethod method, double spacing);

}  // namespace shard
