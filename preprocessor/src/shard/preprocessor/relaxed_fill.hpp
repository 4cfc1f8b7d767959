#pragma once
// The relaxed fill (fill = "relaxed"): the cubic lattice fill of a closed surface, relaxed into a
// body-fitted distribution (particle_relaxation.hpp), so that a curved body's outer layer
// follows its surface half a spacing in instead of a staircase. For geometry files (their
// triangle surface: STL, OBJ, OFF, PLY, and CAD solids as Gmsh meshes them, on a case's
// symmetry planes its modelled side) and for a ball, spherical shell, cylinder or tube, and in 2D
// for planar geometry files (their 2D mesh's outline) and for a disc or annulus, each round
// primitive relaxed as one eighth (a quarter) on mirrors (docs/preprocessor.md, "Relaxed fill").

#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/particle_relaxation.hpp"
#include "shard/preprocessor/primitive_fill.hpp"
#include "shard/preprocessor/shape_fill.hpp"

namespace shard {

/// fill_lattice (cubic) relaxed in the geometry's triangle surface (surface_distance.hpp). The
/// volumes add up to geometry.volume; raw_volume is the sum of the kernel volumes, and
/// fill.relaxation the report. Throws as fill_lattice does.
///
/// With options.mirrors (a case's symmetry planes: perpendicular, at most three), only the part
/// on their modelled side is filled and relaxed, with the planes as mirrors (particles within
/// reach see their images, one that crosses is reflected back): the cubic lattice at half a
/// spacing from the planes, (i + 1/2) s along their normals, and the volumes add up to that
/// part's volume (clipped_volume.hpp, scaled by geometry.volume over the surface's volume), which
/// shape_volume is then. So a half or quarter model of a body symmetric about the planes gets the
/// relaxed piece of the whole, not a cut through a whole relaxed without them. Throws
/// std::invalid_argument also when no lattice point falls inside on that side, or for mirrors
/// that are not perpendicular.
ShapeFill fill_relaxed(const Geometry& geometry, double spacing,
                       const RelaxationOptions& options = {});

/// A ball or shell: the cubic lattice of one octant, at ((i + 1/2) s, (j + 1/2) s, (k + 1/2) s)
/// from the centre, relaxed with the three coordinate planes through the centre as mirrors, then
/// mirrored into the other seven octants. So the fill is mirror-symmetric about those planes, as
/// the polar fill is, and a quarter or an eighth model on symmetry planes through the centre
/// (case_builder.hpp keeps a side) gets the relaxed octants. options.mirrors is ignored. Throws
/// std::invalid_argument for spacing <= 0, too many points, or a spacing that does not resolve
/// the shape (fill_resolution.hpp).
PrimitiveFill<3> fill_relaxed(const SphereShape& sphere, double spacing,
                              const RelaxationOptions& options = {});

/// A cylinder or tube: the cubic lattice of one eighth, a quarter about the axis times half the
/// length, at s ((i + 1/2) e_0 + (j + 1/2) e_1 + (k + 1/2) a) from the centre (a the axis, e_0
/// the coordinate direction most nearly perpendicular to it made perpendicular, e_1 = a x e_0),
/// relaxed in its exact signed distance with the three planes through the centre normal to e_0,
/// e_1 and a as mirrors, then mirrored into the other seven eighths. So the fill is
/// mirror-symmetric about the two planes through the axis (for an axis along a coordinate
/// direction: the coordinate planes) and the mid plane, and a quarter model on symmetry planes
/// through the axis (a Taylor bar) gets relaxed quarters. options.mirrors is ignored. Throws as
/// the sphere's fill does.
PrimitiveFill<3> fill_relaxed(const CylinderShape& cylinder, double spacing,
                              const RelaxationOptions& options = {});

/// A planar shape (plane strain, a 2D geometry file): the square lattice fill (fill_area_lattice)
/// relaxed in its outline, the boundary of its 2D mesh (planar_outline.hpp, outline_distance.hpp),
/// with the 2D kernel; the areas add up to shape.area (exact for a CAD face), raw_area is the sum
/// of the kernel areas, and fill.relaxation the report. With options.mirrors (a case's symmetry
/// planes as lines: normals in the plane, perpendicular, at most two) only the part on their
/// modelled side is filled and relaxed, as the 3D fill above does: the square lattice at (i + 1/2)
/// s from the lines, and the areas add up to that part's area (clipped_area, scaled by shape.area
/// over the outline's), which shape_area is then. Throws std::invalid_argument, naming the file,
/// as fill_area_lattice does, when the mesh's boundary is not a set of separate closed loops, and
/// when no lattice point falls inside on the modelled side.
AreaFill fill_relaxed(const PlanarShape& shape, double spacing,
                      const RelaxationOptions& options = {});

/// A disc or annulus (plane strain): the square lattice of one quadrant, at ((i + 1/2) s, (j +
/// 1/2) s) from the centre, relaxed in its exact signed distance with the 2D kernel
/// (particle_relaxation.hpp) and the two coordinate lines through the centre as mirrors, then
/// mirrored into the other three quadrants: mirror-symmetric about those lines, so a half or
/// quarter model on symmetry planes through the centre takes it. options.mirrors is ignored.
/// Throws as the sphere's fill does.
PrimitiveFill<2> fill_relaxed(const DiscShape& disc, double spacing,
                              const RelaxationOptions& options = {});

}  // namespace shard
