# Shard::preprocessor: geometry import, particle filling and the case builder (CaseSpec -> Model).
# The only place that knows Gmsh and CGAL (docs/architecture.md, "Components and front ends", docs/preprocessor.md).

# Gmsh 4.8 ships no CMake config and no pkg-config file: an imported target from its header and
# library.
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY NAMES gmsh)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Gmsh REQUIRED_VARS GMSH_LIBRARY GMSH_INCLUDE_DIR)
set_package_properties(Gmsh PROPERTIES TYPE REQUIRED URL "https://gmsh.info"
  PURPOSE "STEP, IGES, BREP, .geo and .msh import and meshing (preprocessor)")
if(Gmsh_FOUND AND NOT TARGET Gmsh::Gmsh)
  add_library(Gmsh::Gmsh UNKNOWN IMPORTED GLOBAL)  # GLOBAL: tests build shapes with it
  set_target_properties(Gmsh::Gmsh PROPERTIES IMPORTED_LOCATION "${GMSH_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")
endif()

# CGAL 5.5 is header-only and heavy to compile: it is used in exactly five translation units,
# triangle_mesh_reader.cpp, mesh_self_intersections.cpp, surface_inside_test.cpp,
# surface_distance.cpp and outline_distance.cpp.
find_package(CGAL REQUIRED)
set_package_properties(CGAL PROPERTIES TYPE REQUIRED URL "https://www.cgal.org"
  PURPOSE "STL, OBJ, OFF and PLY import and inside tests (preprocessor)")

add_library(shard_preprocessor
  src/shard/preprocessor/lattice_fill.cpp
  src/shard/preprocessor/staggered_fill.cpp
  src/shard/preprocessor/lattice_points.cpp
  src/shard/preprocessor/fill_resolution.cpp
  src/shard/preprocessor/primitive_shape.cpp
  src/shard/preprocessor/primitive_fill.cpp
  src/shard/preprocessor/polar_fill.cpp
  src/shard/preprocessor/triangle_surface.cpp
  src/shard/preprocessor/volume_mesh.cpp
  src/shard/preprocessor/area_mesh.cpp
  src/shard/preprocessor/planar_inside_test.cpp
  src/shard/preprocessor/planar_outline.cpp
  src/shard/preprocessor/placement.cpp
  src/shard/preprocessor/gmsh_import.cpp
  src/shard/preprocessor/triangle_mesh_check.cpp
  src/shard/preprocessor/off_file.cpp
  src/shard/preprocessor/ply_file_check.cpp
  src/shard/preprocessor/polygon_triangulation.cpp
  src/shard/preprocessor/triangle_mesh_reader.cpp
  src/shard/preprocessor/mesh_self_intersections.cpp
  src/shard/preprocessor/surface_inside_test.cpp
  src/shard/preprocessor/surface_distance.cpp
  src/shard/preprocessor/outline_distance.cpp
  src/shard/preprocessor/primitive_distance.cpp
  src/shard/preprocessor/level_set_grid.cpp
  src/shard/preprocessor/particle_relaxation.cpp
  src/shard/preprocessor/clipped_volume.cpp
  src/shard/preprocessor/relaxed_fill.cpp
  src/shard/preprocessor/geometry.cpp
  src/shard/preprocessor/shape_fill.cpp
  src/shard/preprocessor/contact_builder.cpp
  src/shard/preprocessor/body_overlap.cpp
  src/shard/preprocessor/particle_set_file.cpp
  src/shard/preprocessor/primitive_body.cpp
  src/shard/preprocessor/boundary_builder.cpp
  src/shard/preprocessor/cylinder_hex_mesh.cpp
  src/shard/preprocessor/fe_body_mesh.cpp
  src/shard/preprocessor/case_builder.cpp
  src/shard/preprocessor/velocity_profile.cpp
  src/shard/preprocessor/run_estimate.cpp
  src/shard/preprocessor/fill_estimate.cpp
  src/shard/preprocessor/available_memory.cpp
  src/shard/preprocessor/memory_check.cpp
)
add_library(Shard::preprocessor ALIAS shard_preprocessor)
target_include_directories(shard_preprocessor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shard_preprocessor PUBLIC Shard::case Shard::solver
  PRIVATE Gmsh::Gmsh CGAL::CGAL shard_compile_options)
