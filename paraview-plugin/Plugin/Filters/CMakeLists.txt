# The Shard Fragments and Shard Crack Surfaces filters (docs/paraview.md).
vtk_module_add_module(ShardFilters
  FORCE_STATIC
  CLASSES vtkShardFragments vtkShardCrackSurfaces
  PRIVATE_HEADERS ShardArrayNames.h)
paraview_add_server_manager_xmls(XMLS ShardFilters.xml)
# The solver's header-only unit helpers (core/extent_units.hpp): header-only, nothing is linked.
vtk_module_include(ShardFilters PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../../solver/src)
