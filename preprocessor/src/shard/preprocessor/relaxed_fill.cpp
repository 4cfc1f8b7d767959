#include "shard/preprocessor/relaxed_fill.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "shard/preprocessor/fill_resolution.hpp"
#include "shard/preprocessor/lattice_points.hpp"
#include "shard/preprocessor/primitive_distance.hpp"
#include "shard/preprocessor/surface_distance.hpp"

namespace shard {

ShapeFill fill_relaxed(const Geometry& geometry, double spacing, const RelaxationOptions& options) {
  ShapeFill fill = fill_lattice(geometry, LatticeType::cubic, spacing);
  const SurfaceDistance surface(geometry.surface);
  fill.relaxation =
      relax_particles(fill.x, fill.volume, spacing, fill.shape_volume, surface, options);
  fill.raw_volume = fill.relaxation->kernel_volume;
  return fill;
}

PrimitiveFill<3> fill_relaxed(const SphereShape& sphere, double spacing,
                              const RelaxationOptions& options) {
  if (!(spacing > 0.0)) throw std::invalid_argument(sphere.describe() + ": spacing must be > 0");
  const double per_side = std::ceil(sphere.radius / spacing);
  if (per_side * per_side * per_side > kMaxLatticePoints / 8.0)
    throw std::invalid_argument(sphere.describe() + ": spacing " + std::to_string(spacing) +
                                " m would make more than 2e9 lattice points");
  const long n = static_cast<long>(per_side);
  std::vector<Vec<3>> octant;
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j)
      for (long k = 0; k < n; ++k) {
        const Vec<3> x = sphere.centre + spacing * Vec<3>(i + 0.5, j + 0.5, k + 0.5);
        if (sphere.contains(x)) octant.push_back(x);
      }
  PrimitiveFill<3> fill;
  fill.shape_volume = sphere.volume();
  fill.raw_volume = 8.0 * static_cast<double>(octant.size()) * spacing * spacing * spacing;
  if (octant.empty())
    throw std::invalid_argument(sphere.describe() + ": no lattice point at spacing " +
                                std::to_string(spacing) +
                                " m falls inside the shape: use a smaller spacing");
  refuse_unresolved_fill(sphere.describe(), spacing, 8 * octant.size(), fill.raw_volume,
                         fill.shape_volume, "volume", "is it in metres?");

  RelaxationOptions octant_options = options;
  octant_options.mirrors = {{sphere.centre, Vec<3>::UnitX()},
                            {sphere.centre, Vec<3>::UnitY()},
                            {sphere.centre, Vec<3>::UnitZ()}};
  std::vector<double> volume;
  const SphereDistance surface(sphere);
  RelaxationReport report =
      relax_particles(octant, volume, spacing, fill.shape_volume / 8.0, surface, octant_options);
  report.kernel_volume *= 8.0;
  fill.x.reserve(8 * octant.size());
  fill.volume.reserve(8 * octant.size());
  for (int sign = 0; sign < 8; ++sign) {
    const Vec<3> mirror((sign & 1) ? -1.0 : 1.0, (sign & 2) ? -1.0 : 1.0, (sign & 4) ? -1.0 : 1.0);
    for (std::size_t i = 0; i < octant.size(); ++i) {
      fill.x.push_back(sphere.centre + mirror.cwiseProduct(octant[i] - sphere.centre));
      fill.volume.push_back(volume[i]);
    }
  }
  fill.raw_volume = report.kernel_volume;
  fill.relaxation = report;
  return fill;
}

PrimitiveFill<3> fill_relaxed(const CylinderShape& cylinder, double spacing,
                              const RelaxationOptions& options) {
  PrimitiveFill<3> fill = fill_primitive_lattice(cylinder, LatticeType::cubic, spacing);
  const CylinderDistance surface(cylinder);
  fill.relaxation =
      relax_particles(fill.x, fill.volume, spacing, fill.shape_volume, surface, options);
  fill.raw_volume = fill.relaxation->kernel_volume;
  return fill;
}

}  // namespace shard
