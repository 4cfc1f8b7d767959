#pragma once
// What a body-fitted particle relaxation (particle_relaxation.hpp) reports: how far it converged
// and how well the particles fit the surface and the volume, before (the lattice it starts from)
// and after.

#include <cstddef>

namespace shard {

/// How far the outer layer of a fill stands from where it should: the particles within one
/// spacing s of the surface (signed distance phi > -s) should stand half a spacing in, so that
/// each particle's share of the volume ends at the surface. Errors are | |phi| - s/2 |, in
/// spacings.
struct SurfaceError {
  double rms = 0.0;
  double max = 0.0;
  std::size_t layer = 0;  ///< particles in the outer layer
};

struct RelaxationReport {
  int iterations = 0;
  /// The RMS over the particles of |F_i| h, F_i the background-pressure force of
  /// particle_relaxation.hpp (zero for a uniform distribution): at the lattice, and at the end.
  double residual_before = 0.0;
  double residual_after = 0.0;
  SurfaceError surface_before;  ///< of the lattice fill the relaxation starts from
  SurfaceError surface_after;
  /// m^3, the sum of the particles' kernel volumes 1 / (sum_j W_ij + the surface's part), and
  /// its relative error against the shape's volume, before the volumes are scaled to it.
  double kernel_volume = 0.0;
  double volume_error = 0.0;
  double seconds = 0.0;  ///< wall-clock time of the relaxation
};

}  // namespace shard
