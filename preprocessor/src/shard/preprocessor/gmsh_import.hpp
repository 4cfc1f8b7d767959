#pragma once
// Geometry through Gmsh's C++ API (Gmsh 4.8): CAD files (STEP, IGES, BREP) read by its
// OpenCASCADE kernel, Gmsh scripts (.geo) and Gmsh meshes (.msh). CAD and scripts are meshed by
// Gmsh; a .msh is taken as it is. The result is in the file's own units: placement.hpp scales it.

#include <filesystem>
#include <optional>

#include "shard/preprocessor/area_mesh.hpp"
#include "shard/preprocessor/triangle_surface.hpp"
#include "shard/preprocessor/volume_mesh.hpp"

namespace shard {

/// The most volume elements Gmsh is asked for at once: a guard against a mesh size given in the
/// wrong unit, which would otherwise exhaust the memory.
inline constexpr double kMaxVolumeCells = 1e8;

struct GmshImportOptions {
  /// Largest element size (Mesh.MeshSizeMax) in file units, used as given; 0: from spacing.
  double mesh_size = 0.0;
  /// The particle spacing in file units, which sets the size when mesh_size is 0: a volume mesh
  /// (a mesh fill) gets elements of the spacing; a surface mesh (for the inside test of a lattice
  /// fill) the spacing but no less than 1/100 of the bounding-box diagonal, since its chordal error
  /// h^2 / (8 r) on a curve of radius r is what matters, not the spacing (for a sphere of radius R
  /// at that floor, 1.5e-4 R). 0 as well: Gmsh's default size.
  double spacing = 0.0;
  bool volume_mesh = false;  ///< tetrahedralise CAD and scripts (a surface mesh suffices otherwise)
};

/// A solid read through Gmsh, in file units.
struct GmshShape {
  TriangleSurface surface;         ///< the outer boundary of the volumes (for inside tests)
  std::optional<VolumeMesh> mesh;  ///< the volume mesh: from a .msh, or when volume_mesh was asked
                                   ///< for, or when there is no CAD volume (see cad_volume)
  std::optional<double> cad_volume;  ///< the exact volume of the OpenCASCADE solids (file units^3);
                                     ///< absent for .msh and built-in-kernel .geo files
};

/// Whether the file is one for Gmsh by its extension (.step .stp .iges .igs .brep .geo .msh).
bool is_gmsh_file(const std::filesystem::path& file);

/// Reads the file with Gmsh and meshes it when it is not a mesh already. Throws GeometryError when
/// the file is missing or unreadable, holds no volume (a 2D mesh or surfaces only), cannot be
/// meshed, or has volume elements other than tetrahedra and hexahedra (first-order corners of
/// higher-order elements are used). Opens and closes its own Gmsh session: it must not be called
/// while the caller has one open, nor from two threads at once (Gmsh has one global state).
GmshShape import_gmsh_shape(const std::filesystem::path& file, const GmshImportOptions& options);

/// A planar shape read through Gmsh, in file units.
struct GmshArea {
  AreaMesh mesh;
  std::optional<double> cad_area;  ///< the exact area of the OpenCASCADE faces (file units^2)
};

/// A planar 2D mesh for a plane-strain body: the triangles and quadrangles of a .msh as they are,
/// or of the surfaces of a CAD file or script meshed by Gmsh (mesh_size, else spacing, sets the
/// element size), in file units. Throws GeometryError when the file is missing or unreadable,
/// holds volume elements or no surface, has elements out of the z = 0 plane, or has 2D elements
/// other than triangles and quadrangles. The same session rules as import_gmsh_shape.
GmshArea import_gmsh_area(const std::filesystem::path& file, const GmshImportOptions& options);

}  // namespace shard
