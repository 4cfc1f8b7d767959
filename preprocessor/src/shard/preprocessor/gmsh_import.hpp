#pragma once
// Geometry through Gmsh's C++ API (Gmsh 4.8): CAD files (STEP, IGES, BREP) read by its
// OpenCASCADE kernel, Gmsh scripts (.geo) and Gmsh meshes (.msh). CAD and scripts are meshed by
// Gmsh; a .msh is taken as it is. The result is in the file's own units: placement.hpp scales it.

#include <filesystem>
#include <optional>

#include "shard/preprocessor/triangle_surface.hpp"
#include "shard/preprocessor/volume_mesh.hpp"

namespace shard {

struct GmshImportOptions {
  double mesh_size = 0.0;    ///< largest element size (Mesh.MeshSizeMax) in file units; 0: Gmsh's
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

}  // namespace shard
