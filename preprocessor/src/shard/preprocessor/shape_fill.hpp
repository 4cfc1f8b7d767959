#pragma once
// Particles that fill a shape from a geometry file (geometry.hpp): on a lattice inside its
// surface, or one per cell of its volume mesh. Each particle carries its own volume; a body's
// particle masses are its density times these volumes.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shard/case/case_kinds.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/lattice_points.hpp"
#include "shard/preprocessor/relaxation_report.hpp"

namespace shard {

/// "lattice", "hcp", "mesh", "polar" or "relaxed" (the names of the case file and of `shard fill
/// --method`, kFillMethodNames of case/case_kinds.hpp).
std::string_view to_string(FillMethod method);

/// A filled shape.
struct ShapeFill {
  std::vector<Vec<3>> x;       ///< m, particle positions
  std::vector<double> volume;  ///< m^3, per particle; they add up to shape_volume
  /// m^3, Geometry::volume (for a relaxed fill on mirrors, that of the part it fills)
  double shape_volume = 0.0;
  /// m^3, what the particles represent before any correction: for a lattice the number of points
  /// inside times the volume per lattice point, for a mesh fill the sum of the cell volumes. Its
  /// error against shape_volume measures how well the particles resolve the shape.
  double raw_volume = 0.0;
  double spacing = 0.0;  ///< m, the lattice spacing (0 for a mesh fill)
  /// The relaxed fill's report (relaxed_fill.hpp); empty for the other fills.
  std::optional<RelaxationReport> relaxation;
};

/// Lattice points inside the shape's surface at nearest-neighbour distance spacing. The particle
/// volumes, each the lattice point volume at first, are scaled by shape_volume / raw_volume so
/// that their sum is the shape's volume (exact for CAD solids). Throws std::invalid_argument for
/// spacing <= 0 or a shape too thin to hold a single lattice point.
ShapeFill fill_lattice(const Geometry& geometry, LatticeType type, double spacing);

/// One particle per cell of the volume mesh at the cell's centroid, with the cell's volume: the
/// volumes add up to the mesh volume to round-off, and a graded mesh gives graded particles.
/// Throws std::invalid_argument when the geometry has no volume mesh or a cell has no volume.
ShapeFill fill_mesh(const Geometry& geometry);

/// fill_lattice, fill_mesh or fill_relaxed (relaxed_fill.hpp) by method; spacing is ignored by
/// the mesh fill. Throws
/// std::invalid_argument for the polar fill (round primitive shapes only, polar_fill.hpp).
ShapeFill fill_shape(const Geometry& geometry, FillMethod method, double spacing);

/// The particles of a planar shape (plane strain): of a 2D mesh fill one per cell at its centroid,
/// with the cell's area (m^2); of a lattice or relaxed fill, the points inside.
struct AreaFill {
  std::vector<Vec<2>> x;
  std::vector<double> area;  ///< m^2 (per unit thickness: m^3 per m)
  /// m^2, what the areas add up to: PlanarShape::area (for a relaxed fill on mirrors, that of the
  /// part it fills; for a mesh fill, the cells' areas)
  double shape_area = 0.0;
  double raw_area = 0.0;  ///< m^2, before any correction (as ShapeFill::raw_volume)
  /// The relaxed fill's report (relaxed_fill.hpp); empty for the other fills.
  std::optional<RelaxationReport> relaxation;
};

/// One particle per cell of a 2D mesh (plane strain): areas add up to the mesh area to round-off.
/// Clockwise cells are taken with their area's magnitude; throws std::invalid_argument for a cell
/// of no area.
AreaFill fill_area_mesh(const AreaMesh& mesh);

/// Square (LatticeType::cubic) or hexagonal (LatticeType::hcp) lattice points inside a planar
/// shape, with areas scaled so that they add up to the shape's area, as fill_lattice does in 3D.
/// Throws std::invalid_argument for spacing <= 0 or when no point falls inside.
AreaFill fill_area_lattice(const PlanarShape& shape, LatticeType type, double spacing);

}  // namespace shard
