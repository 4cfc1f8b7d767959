# What the fuzzers found, as unit tests of every build (the inputs in findings/<harness>/).
shard_add_test(test_fuzz_findings SOURCES test_fuzz_findings.cpp test_mesh_findings.cpp LABELS unit)

# libFuzzer harnesses of the readers (docs/testing.md, "Fuzzing"): built with SHARD_FUZZ=ON
# (Clang only, cmake/ShardSanitizers.cmake). Each harness has a seed corpus in corpus/<name>/;
# `scripts/bootstrap fuzz` runs each for a bounded time from it.
if(NOT SHARD_FUZZ)
  return()
endif()
#
# The harnesses do not link Shard::solver: building the whole solver with the sanitizers and the
# coverage instrumentation takes most of an hour on two cores, and the readers need a small part
# of it. the shard_fuzz_* libraries compile that part (the readers' own sources and what they call: the
# HDF5 support, the material registry the case reader checks names against); as a static library
# it lets each harness take only the objects it needs. A reader that comes to need another source
# fails to link here, which names the missing symbol.
set(src ${PROJECT_SOURCE_DIR}/solver/src/shard)
file(GLOB material_sources ${src}/materials/*.cpp)
# The models and their registry are what the case reader needs; the runtime of the materials
# (stress updates, the programmed burn) is not read from a file.
list(FILTER material_sources EXCLUDE REGEX
  "/(material|strength_update|radial_return|deviatoric_stress|programmed_burn)\\.cpp$")
file(GLOB case_sources ${src}/case/*.cpp)
# One library per reader, so that a harness builds only its own.
function(shard_add_fuzz_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/solver/src
    ${PROJECT_SOURCE_DIR}/preprocessor/src ${PROJECT_BINARY_DIR}/solver/src/shard/materials)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX HDF5::HDF5
    PRIVATE shard_compile_options)
endfunction()
shard_add_fuzz_library(shard_fuzz_hdf5 ${src}/io/hdf5_support.cpp ${src}/io/hdf5_superblock.cpp
  ${src}/io/hdf5_object_headers.cpp)
shard_add_fuzz_library(shard_fuzz_results ${src}/io/result_format.cpp ${src}/io/result_file.cpp
  ${src}/io/result_checks.cpp ${src}/io/csv_export.cpp ${src}/io/fragment_report.cpp)
shard_add_fuzz_library(shard_fuzz_case ${case_sources} ${material_sources}
  ${PROJECT_BINARY_DIR}/solver/src/shard/materials/model_list.cpp ${src}/core/nearest_key.cpp)
target_link_libraries(shard_fuzz_case PUBLIC tomlplusplus::tomlplusplus)
set(pre ${PROJECT_SOURCE_DIR}/preprocessor/src/shard/preprocessor)
shard_add_fuzz_library(shard_fuzz_meshes ${pre}/triangle_mesh_reader.cpp
  ${pre}/triangle_mesh_check.cpp ${pre}/mesh_self_intersections.cpp ${pre}/triangle_surface.cpp
  ${pre}/polygon_triangulation.cpp ${pre}/off_file.cpp ${pre}/ply_file_check.cpp
  ${pre}/surface_inside_test.cpp)
target_link_libraries(shard_fuzz_meshes PUBLIC CGAL::CGAL)
shard_add_fuzz_library(shard_fuzz_particle_sets ${pre}/particle_set_file.cpp
  ${src}/case/particle_set_header.cpp)

function(shard_add_fuzzer name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} shard_fuzz_hdf5 shard_compile_options)
  set_property(GLOBAL APPEND PROPERTY SHARD_FUZZERS ${name})
endfunction()

shard_add_fuzzer(fuzz_case_reader SOURCES fuzz_case_reader.cpp LIBRARIES shard_fuzz_case)
foreach(format stl obj off ply)
  shard_add_fuzzer(fuzz_mesh_${format} SOURCES fuzz_triangle_mesh.cpp
    LIBRARIES shard_fuzz_meshes DEFINITIONS SHARD_FUZZ_MESH_EXTENSION=".${format}")
endforeach()
# The closed read with the repair (shard fill --repair), for the formats a repair is asked of.
foreach(format stl obj)
  shard_add_fuzzer(fuzz_mesh_${format}_repair SOURCES fuzz_triangle_mesh.cpp
    LIBRARIES shard_fuzz_meshes
    DEFINITIONS SHARD_FUZZ_MESH_EXTENSION=".${format}" SHARD_FUZZ_MESH_REPAIR)
endforeach()
shard_add_fuzzer(fuzz_particle_set SOURCES fuzz_particle_set.cpp LIBRARIES shard_fuzz_particle_sets)
shard_add_fuzzer(fuzz_result_reader SOURCES fuzz_result_reader.cpp LIBRARIES shard_fuzz_results)

get_property(fuzzers GLOBAL PROPERTY SHARD_FUZZERS)
add_custom_target(shard_fuzzers DEPENDS ${fuzzers})
