#pragma once
// A shape from a geometry file, placed in the model and in SI units: the one entry point for
// every file kind the preprocessor reads (docs/preprocessor.md). CAD files (STEP, IGES, BREP),
// Gmsh scripts and meshes go through Gmsh (gmsh_import.hpp); STL, OBJ, OFF and PLY through CGAL
// (triangle_mesh_reader.hpp).

#include <filesystem>
#include <optional>
#include <string>

#include "shard/preprocessor/area_mesh.hpp"
#include "shard/preprocessor/placement.hpp"
#include "shard/preprocessor/triangle_mesh_check.hpp"
#include "shard/preprocessor/triangle_surface.hpp"
#include "shard/preprocessor/volume_mesh.hpp"

namespace shard {

struct GeometryOptions {
  Placement placement;     ///< units (scale), rotation and position
  double mesh_size = 0.0;  ///< m, largest element Gmsh makes for CAD and scripts; 0: from spacing
  double spacing = 0.0;    ///< m, the particle spacing that sizes Gmsh's elements (gmsh_import.hpp)
  bool volume_mesh = false;  ///< tetrahedralise CAD and scripts (needed for a mesh fill)
  bool repair = false;       ///< repair an STL/OBJ/OFF/PLY mesh that fails a check (if it can)
};

/// Where Geometry::volume comes from, best first.
enum class VolumeSource {
  cad,          ///< the OpenCASCADE solids: exact for the CAD shape
  volume_mesh,  ///< the sum of the cell volumes of the volume mesh
  surface,      ///< the volume the closed triangle surface encloses (exact for that surface)
};

std::string to_string(VolumeSource source);

struct Geometry {
  std::filesystem::path file;
  TriangleSurface surface;         ///< m, closed boundary (for inside tests)
  std::optional<VolumeMesh> mesh;  ///< m, when the file is a volume mesh or one was made
  double volume = 0.0;             ///< m^3, the shape's volume (see volume_source)
  VolumeSource volume_source = VolumeSource::surface;
  MeshRepairReport repair;  ///< what GeometryOptions::repair changed (triangle mesh files only)
};

/// Reads, meshes if need be, checks and places a geometry file. Throws GeometryError naming the
/// file and what is wrong with it (missing, unreadable, unknown extension, not closed, no volume,
/// a 2D mesh), and std::invalid_argument for bad options.
Geometry load_geometry(const std::filesystem::path& file, const GeometryOptions& options);

/// A planar shape for a plane-strain body, in m, in the x-y plane.
struct PlanarShape {
  std::filesystem::path file;
  AreaMesh mesh;      ///< m
  double area = 0.0;  ///< m^2, exact for CAD faces, else the mesh's area
  VolumeSource area_source = VolumeSource::volume_mesh;  ///< cad or volume_mesh (here: the 2D mesh)
};

/// A planar 2D mesh from a Gmsh file (.msh, .geo, STEP/IGES/BREP faces) for a plane-strain body,
/// scaled by placement.scale and moved by placement.translate (x and y); a 2D body is not rotated.
/// Throws GeometryError as import_gmsh_area does, and for files Gmsh does not read.
PlanarShape load_planar_shape(const std::filesystem::path& file, const GeometryOptions& options);

}  // namespace shard
