# Preprocessor tests: geometry import and its errors, lattice and mesh fills, primitive shapes and
# their fills, the case file's geometry-file and primitive shapes. They write their geometry themselves (STL text, Gmsh's OCC API).
shard_add_test(test_volume_mesh SOURCES test_volume_mesh.cpp LABELS unit)
shard_add_test(test_geometry_import SOURCES test_geometry_import.cpp LABELS unit
  LIBRARIES Gmsh::Gmsh)
shard_add_test(test_shape_fill SOURCES test_shape_fill.cpp LABELS unit LIBRARIES Gmsh::Gmsh)
shard_add_test(test_file_shape_case SOURCES test_file_shape_case.cpp LABELS unit
  LIBRARIES Gmsh::Gmsh)
shard_add_test(test_case_builder_materials SOURCES test_case_builder_materials.cpp LABELS unit)
shard_add_test(test_primitive_shapes SOURCES test_primitive_shapes.cpp LABELS unit)
shard_add_test(test_primitive_shape_case SOURCES test_primitive_shape_case.cpp LABELS unit)
shard_add_test(test_boundary_builder SOURCES test_boundary_builder.cpp LABELS unit
  LIBRARIES Gmsh::Gmsh)
shard_add_test(test_velocity_profile SOURCES test_velocity_profile.cpp LABELS unit)
shard_add_test(test_fe_body_case SOURCES test_fe_body_case.cpp LABELS unit)
shard_add_test(test_cylinder_hex_mesh SOURCES test_cylinder_hex_mesh.cpp LABELS unit)
shard_add_test(test_fe_mesh_file SOURCES test_fe_mesh_file.cpp LABELS unit LIBRARIES Gmsh::Gmsh)
shard_add_test(test_fe_contact_case SOURCES test_fe_contact_case.cpp LABELS unit)
shard_add_test(test_staggered_fill SOURCES test_staggered_fill.cpp LABELS unit)
shard_add_test(test_mesh_checks SOURCES test_mesh_checks.cpp LABELS unit LIBRARIES Gmsh::Gmsh)
shard_add_test(test_run_estimate SOURCES test_run_estimate.cpp LABELS unit)
# Mesh files' polygons and Shard's own OFF reader (the OFF test compares with CGAL's reader).
shard_add_test(test_polygon_triangulation SOURCES test_polygon_triangulation.cpp LABELS unit)
find_package(CGAL REQUIRED)
shard_add_test(test_off_file SOURCES test_off_file.cpp LABELS unit LIBRARIES CGAL::CGAL)
# The body-fitted particle relaxation and the relaxed fill (meshes written by the tests).
shard_add_test(test_particle_relaxation SOURCES test_particle_relaxation.cpp LABELS unit
  LIBRARIES Gmsh::Gmsh)
# The outline of a 2D mesh, its signed distance (CGAL) and its area on mirror lines.
shard_add_test(test_planar_outline SOURCES test_planar_outline.cpp LABELS unit
  LIBRARIES Gmsh::Gmsh)
shard_add_test(test_fe_tie_case SOURCES test_fe_tie_case.cpp LABELS unit)
