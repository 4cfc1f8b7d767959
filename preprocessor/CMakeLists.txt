# Shard::preprocessor: geometry import, particle filling and the case builder (CaseSpec -> Model).
# The only place that will know Gmsh and CGAL (issue 6); for now primitives on a lattice.
add_library(shard_preprocessor
  src/shard/preprocessor/lattice_fill.cpp
  src/shard/preprocessor/case_builder.cpp
)
add_library(Shard::preprocessor ALIAS shard_preprocessor)
target_include_directories(shard_preprocessor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shard_preprocessor PUBLIC Shard::solver PRIVATE shard_compile_options)
