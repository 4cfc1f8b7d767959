#include "shard/preprocessor/fill_estimate.hpp"

#include "shard/preprocessor/lattice_points.hpp"

namespace shard {

namespace {
/// Bytes a kept particle costs a fill: its position (twice, while the vector grows), its volume
/// and the writer's copy of its position.
constexpr double kBytesPerParticle = 2 * 24 + 8 + 24;
/// Bytes a lattice point of the bounding box costs while it is classified.
constexpr double kBytesPerCandidate = 24 + 1;
/// Bytes of a cell's moments in a mesh fill (volume and centroid).
constexpr double kBytesPerCell = 32;
/// Bytes a particle costs the relaxation besides (particle_relaxation.cpp): its signed distance,
/// distance moved, normal, force, its copy and images for the cell list (reserved twice), and
/// the cell list's index and sort entries.
constexpr double kBytesPerRelaxedParticle = 8 + 8 + 24 + 24 + 2 * 24 + 8 + 4;
}  // namespace

FillEstimate estimate_fill(const Geometry& geometry, FillMethod method, double spacing) {
  FillEstimate estimate;
  if (method == FillMethod::mesh) {
    const double cells = geometry.mesh ? static_cast<double>(geometry.mesh->cell_count()) : 0.0;
    estimate.particles = cells;
    estimate.bytes = cells * (kBytesPerParticle + kBytesPerCell);
    return estimate;
  }
  const LatticeType type = method == FillMethod::hcp ? LatticeType::hcp : LatticeType::cubic;
  const double point_volume = lattice_point_volume(type, spacing);
  const auto [min, max] = bounding_box(geometry.surface);
  const Vec<3> size = max - min;
  const double candidates = size.prod() / point_volume;
  estimate.particles = geometry.volume / point_volume;
  estimate.bytes = candidates * kBytesPerCandidate + estimate.particles * kBytesPerParticle;
  if (method == FillMethod::relaxed)
    estimate.bytes += estimate.particles * kBytesPerRelaxedParticle;
  return estimate;
}

}  // namespace shard
